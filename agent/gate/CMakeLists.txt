coulomb_layer(coulomb_agent_gate SOURCES src/gate.cpp PUBLIC coulomb_agent_protocol)
