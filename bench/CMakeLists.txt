# Synthetic frames shared by the output tests and the output benchmark.
add_library(crater_synthetic_frame STATIC synthetic_frame.cpp)
target_link_libraries(crater_synthetic_frame PUBLIC crater_sim)
