demsph_add_test(readme_commands_test SOURCES readme_commands_test.cpp)
# The suites named *Slow and slowRun() (verification/slow_mode.hpp); its SlowModeSlow tests carry the label `slow`.
demsph_add_test(slow_mode_test SOURCES slow_mode_test.cpp)
