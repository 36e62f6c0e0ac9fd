# Host file helpers shared by every layer that writes or reads files (model
# files, calibrations, board files, recordings): one atomic replace, one number
# reader. Linux/POSIX only; never in the core.
add_library(glovebridge_files STATIC src/atomic_file.cpp src/number_parse.cpp)
target_include_directories(glovebridge_files PUBLIC include)
