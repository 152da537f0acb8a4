add_subdirectory(minimal)
