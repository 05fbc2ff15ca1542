# Picture tests: the figures and pages show what the records say (tests/pictures/*.py).
