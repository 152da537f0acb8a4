# The framework: libraries every component process builds on (no process lives here).
ethoarena_add_subdirectories()
