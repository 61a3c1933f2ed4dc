coulomb_layer(coulomb_agent_protocol SOURCES src/names.cpp PUBLIC coulomb_agent_core)
