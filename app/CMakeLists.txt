add_subdirectory(harley)
