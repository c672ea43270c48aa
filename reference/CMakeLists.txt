# The serial reference solver: geometry (bottom layer), case reading, output, and the demsph CLI.
add_subdirectory(geometry)
add_subdirectory(cases)
add_subdirectory(app)
