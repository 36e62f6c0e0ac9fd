add_subdirectory(glovectl)
