# covernet_security: the key material of DDS Security (docs/security.md, "Key
# material"): CAs, certificates, private keys and signed documents, written and
# checked with OpenSSL's libcrypto. It knows neither Fast DDS nor any mission:
# what a process may publish and subscribe comes in as data.
covernet_layer(NAME covernet_security DIR security
  SOURCES
    certificate.cpp
    certificate_authority.cpp
    certificate_chain.cpp
    domain_range.cpp
    file_text.cpp
    governance_document.cpp
    host_export.cpp
    key_material.cpp
    key_material_layout.cpp
    manifest.cpp
    memory_bio.cpp
    new_file.cpp
    openssl_error.cpp
    permissions_document.cpp
    private_key.cpp
    process_files.cpp
    smime_document.cpp
    subject_name.cpp
    validity.cpp
    xml_text.cpp
  DEPS covernet_io
  LIBS OpenSSL::Crypto nlohmann_json::nlohmann_json
)
