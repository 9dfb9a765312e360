# covernet_dtn: custody stores, the per-hop store-and-forward node, links.
covernet_layer(NAME covernet_dtn DIR core/dtn
  SOURCES
    contact_model.cpp
    dtn_node.cpp
    memory_bundle_store.cpp
    report_log.cpp
    sqlite_bundle_store.cpp
    sqlite_database.cpp
    store_batch.cpp
  DEPS covernet_step covernet_geometry
  LIBS SQLite::SQLite3
)
