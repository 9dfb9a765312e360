# covernet_io: whole files in and out: atomic checked writes, bounded reads.
covernet_layer(NAME covernet_io DIR core/io
  SOURCES
    atomic_file.cpp
    bounded_read.cpp
)
