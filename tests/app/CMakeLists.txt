ringtwist_test(app_cli_test cli_test.cpp LIBS nlohmann_json::nlohmann_json)
add_dependencies(app_cli_test ringtwist)
