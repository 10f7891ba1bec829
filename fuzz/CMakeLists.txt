# fuzz/: libFuzzer targets (clang preset "fuzz"); the first targets arrive with the controller issue.
