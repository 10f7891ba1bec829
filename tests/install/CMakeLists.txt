# install-tree consumer test (being implemented)
