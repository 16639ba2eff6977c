# Chart tests: filled in by the next commit.
