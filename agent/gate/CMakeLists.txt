# nlohmann-json is header-only: the referee box's JSON adds nothing a robot has to install.
# libsodium seals the team intranet (crypto_auth), as it checks the bundle's manifest.
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
coulomb_layer(coulomb_agent_gate SOURCES src/gate.cpp src/synthetic_camera.cpp src/device_wire.cpp src/udp_channels.cpp src/udp_intranet.cpp
              src/channel_registry.cpp src/channel_spec.cpp src/refbox_wire.cpp src/refbox_client.cpp src/intranet_seal.cpp src/fixed_point_motors.cpp
              PUBLIC coulomb_agent_protocol PRIVATE nlohmann_json::nlohmann_json PkgConfig::SODIUM)
