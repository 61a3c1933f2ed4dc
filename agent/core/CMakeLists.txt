coulomb_layer(coulomb_agent_core SOURCES src/xml_file.cpp src/atomic_write.cpp src/number_text.cpp PUBLIC Eigen3::Eigen tinyxml2::tinyxml2)
