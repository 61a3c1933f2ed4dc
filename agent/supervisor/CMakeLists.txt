coulomb_layer(coulomb_agent_supervisor
  SOURCES src/event_log.cpp src/checkpoint.cpp src/supervisor.cpp
  PUBLIC coulomb_agent_protocol
  PRIVATE Threads::Threads)  # the checkpoint's writer thread
