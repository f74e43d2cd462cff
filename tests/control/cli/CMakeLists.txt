# The fuzzy and net commands (cli/commands/fuzzy_command.cpp, net_command.cpp), run in-process.
kitchensim_add_test(control_cli_test
  SOURCES
    fuzzy_command_test.cpp
    net_command_test.cpp
  LIBS kitchensim_experiment)
