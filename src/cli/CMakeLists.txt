# steepwalk CLI (being implemented)
