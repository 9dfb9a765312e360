# covernet_io: whole files in and out: atomic checked writes, bounded reads,
# text escaped for XML files.
covernet_layer(NAME covernet_io DIR core/io
  SOURCES
    atomic_file.cpp
    bounded_read.cpp
    xml_escape.cpp
)
