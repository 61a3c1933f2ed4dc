coulomb_layer(coulomb_agent_gate SOURCES src/gate.cpp src/synthetic_camera.cpp PUBLIC coulomb_agent_protocol)
