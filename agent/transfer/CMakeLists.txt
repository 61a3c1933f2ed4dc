coulomb_layer(coulomb_agent_transfer
  SOURCES src/omni_wheel.cpp src/intranet.cpp src/referee_state.cpp src/transfer_layer.cpp
  PUBLIC coulomb_agent_protocol)
