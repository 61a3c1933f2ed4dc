# Deployable bundles: the manifest a robot verifies before it runs (SHA-256 from libsodium).
find_package(PkgConfig REQUIRED)
pkg_check_modules(SODIUM REQUIRED IMPORTED_TARGET libsodium)
coulomb_layer(coulomb_agent_bundle SOURCES src/manifest.cpp PUBLIC coulomb_agent_core PRIVATE coulomb_agent_params PkgConfig::SODIUM)
