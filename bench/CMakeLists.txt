# Measurement tools of the bench/ scripts (not installed).
add_executable(fdem_memory_latency memory_latency.cpp)
