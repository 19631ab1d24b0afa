runsafe_add_plugin(provision_sinusoid SOURCES sinusoid.cpp LINK nlohmann_json::nlohmann_json)
