marops_add_test(test_protocol
  SOURCES client_messages_test.cpp server_messages_test.cpp catalogue_test.cpp
  LIBS marops_protocol marops_models
  LABELS protocol)
