# covernet_security: the key material of DDS Security (docs/security.md, "Key
# material"): CAs, certificates, private keys and signed documents, written and
# checked with OpenSSL's libcrypto. It knows neither Fast DDS nor any mission:
# what a process may publish and subscribe comes in as data.
covernet_layer(NAME covernet_security DIR security
  SOURCES
    key_material_layout.cpp
    process_files.cpp
    subject_name.cpp
  LIBS OpenSSL::Crypto
)
