# DDS-layer tests
