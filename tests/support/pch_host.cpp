// Host of the precompiled header that the test executables reuse (tests/support/CMakeLists.txt): an executable, so
// that it is compiled with exactly the flags of a test (-fPIE, the sanitizers, the definitions of steepwalk_testing).
int main() { return 0; }
