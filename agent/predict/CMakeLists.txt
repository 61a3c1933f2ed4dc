coulomb_layer(coulomb_agent_predict SOURCES src/track.cpp src/predict_layer.cpp PUBLIC coulomb_agent_protocol)
