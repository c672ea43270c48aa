# The serial reference solver: geometry (bottom layer), case reading, output, running a case, and the
# demsph CLI. sph/ is header-only (templates over the kernels/ variants) and has no target of its own.
add_subdirectory(geometry)
add_subdirectory(dem)
add_subdirectory(cases)
add_subdirectory(io)
add_subdirectory(run)
add_subdirectory(app)
