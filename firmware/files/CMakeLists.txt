# Host file helpers shared by every layer that writes files (model files,
# calibrations): one atomic replace. Linux/POSIX only; never in the core.
add_library(glovebridge_files STATIC src/atomic_file.cpp)
target_include_directories(glovebridge_files PUBLIC include)
