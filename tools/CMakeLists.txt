add_subdirectory(meko)
