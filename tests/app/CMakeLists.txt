ringtwist_test(app_cli_test cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(app_cli_test ringtwist)
ringtwist_test(app_ring_cli_test ring_cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(app_ring_cli_test ringtwist)
