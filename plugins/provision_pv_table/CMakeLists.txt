runsafe_add_plugin(provision_pv_table SOURCES pv_table.cpp LINK nlohmann_json::nlohmann_json)
