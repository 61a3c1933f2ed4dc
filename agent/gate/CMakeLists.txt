coulomb_layer(coulomb_agent_gate SOURCES src/gate.cpp src/synthetic_camera.cpp src/device_wire.cpp src/udp_channels.cpp
              src/channel_registry.cpp
              PUBLIC coulomb_agent_protocol)
