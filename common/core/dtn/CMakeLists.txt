# covernet_dtn: custody stores, the per-hop store-and-forward node, links.
covernet_layer(NAME covernet_dtn DIR core/dtn
  SOURCES
    ack_timeout.cpp
    contact_model.cpp
    dtn_node.cpp
    memory_bundle_store.cpp
    report_log.cpp
    retransmission_timer.cpp
    rtt_estimator.cpp
    sqlite_bundle_store.cpp
    sqlite_database.cpp
    store_seal.cpp
    store_batch.cpp
  DEPS covernet_step covernet_geometry covernet_io
  LIBS SQLite::SQLite3
)
