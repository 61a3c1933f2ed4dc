coulomb_layer(coulomb_agent_params SOURCES src/theta.cpp src/psi_choice.cpp src/team_file.cpp PUBLIC coulomb_agent_protocol)
