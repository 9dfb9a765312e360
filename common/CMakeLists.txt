# core: pure C++ domain logic, no DDS. dds: the only code that includes Fast DDS.
# process: what every agent process main shares (wires core to dds).
add_subdirectory(core)
add_subdirectory(dds)
add_subdirectory(process)
