# covernet_dds: the only code in covernet that includes Fast DDS headers; it sees
# no mission kind (area/, ropeway/, scatter/), only the core mechanisms, and the
# key-material checks of security/ (DDS Security's files). OpenSSL's libcrypto:
# the HMAC of the clock's messages (mac_key.cpp), the PKI-DH prefix (subject_prefix.cpp).
covernet_layer(NAME covernet_dds DIR dds
  SOURCES
    agent_liveliness.cpp
    clock_message_auth.cpp
    detail/discovered_names.cpp
    detail/subject_prefix.cpp
    coverage_status_publisher.cpp
    envelope_conversion.cpp
    envelope_digest.cpp
    envelope_inbox.cpp
    impaired_outbox.cpp
    lockstep_agent_host.cpp
    lockstep_clock.cpp
    mac_key.cpp
    mission_monitor.cpp
    mscr_status_publisher.cpp
    participant.cpp
    participant_key.cpp
    sender_check.cpp
    heartbeat.cpp
    qos.cpp
    state_writer.cpp
    step_barrier.cpp
    untyped_writer.cpp
    untyped_reader.cpp
  DEPS covernet_step covernet_dtn covernet_lockstep covernet_coverage covernet_mscr covernet_security
  LIBS covernet_idl fastrtps OpenSSL::Crypto spdlog::spdlog
)

# Programs find their profile at <exe dir>/../share/covernet/fastdds/, so the build
# tree mirrors the install layout (bin/ and tests/ are both one level below the root).
# configure_file re-runs CMake when a profile changes; CONFIGURE_DEPENDS catches new ones.
file(GLOB COVERNET_FASTDDS_PROFILES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/deploy/fastdds/*.xml)
foreach(profile IN LISTS COVERNET_FASTDDS_PROFILES)
  get_filename_component(profile_name ${profile} NAME)
  configure_file(${profile} ${CMAKE_BINARY_DIR}/share/covernet/fastdds/${profile_name} COPYONLY)
endforeach()
install(FILES ${COVERNET_FASTDDS_PROFILES} DESTINATION share/covernet/fastdds)
