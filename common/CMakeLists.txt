# core: pure C++ domain logic, no DDS. dds: the only code that includes Fast DDS.
add_subdirectory(core)
add_subdirectory(dds)
