# verification cases: each adds its own CTest tests
