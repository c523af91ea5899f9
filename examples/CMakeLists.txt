# examples/ holds YAML scenarios run with `telecosim run` (see README.md);
# nothing to build here yet.
