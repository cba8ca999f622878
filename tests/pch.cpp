// The owner of the tests' precompiled header (tests/CMakeLists.txt: ece_test_pch); nothing else.
