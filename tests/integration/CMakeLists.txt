# Integration tests run the executables on real scenes (see each test's header).
