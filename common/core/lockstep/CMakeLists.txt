# covernet_lockstep: lockstep scheduling: scheduler, in-process runner, loss announcer, published steps log, transport delay;
# the real-time clock's end rule and schedule lag.
covernet_layer(NAME covernet_lockstep DIR core/lockstep
  SOURCES
    in_process_runner.cpp
    lockstep_scheduler.cpp
    loss_announcer.cpp
    published_steps_log.cpp
    realtime_completion.cpp
    realtime_pace.cpp
    schedule_lag.cpp
    transport_delay.cpp
  DEPS covernet_step covernet_dtn
  LIBS Threads::Threads nlohmann_json::nlohmann_json
)
