# Server tests: an in-process server on an ephemeral port with real WebSocket clients. ThreadSanitizer-clean
# (CI: -DMAROPS_TSAN=ON, ctest -L server).
marops_add_test(test_server
  SOURCES server_test.cpp limits_test.cpp sim_host_test.cpp replay_console_test.cpp http_test.cpp
  LIBS marops_app
  LABELS server)
