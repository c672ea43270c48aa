# The project's own rules: the README's commands and .ci/run in step; the repository stands alone (no path
# outside it) and its reference data name their sources.
demsph_add_test(readme_commands_test SOURCES readme_commands_test.cpp)
demsph_add_test(repository_test SOURCES repository_test.cpp)
# The suites named *Slow and slowRun() (verification/slow_mode.hpp); its SlowModeSlow tests carry the label `slow`.
demsph_add_test(slow_mode_test SOURCES slow_mode_test.cpp)
