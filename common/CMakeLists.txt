# core: pure C++ domain logic, no DDS. dds: the only code that includes Fast DDS.
# web: the dashboard's HTTP server (cpp-httplib) and its embedded page.
# process: what every agent process main shares (wires core to dds).
add_subdirectory(core)
add_subdirectory(dds)
add_subdirectory(web)
add_subdirectory(process)
