# Communication cost of the decomposition (halo refresh, rebuild, reductions): a plain
# MPI program, run by haloExchange.sh on 1, 2, 4 ... ranks.
add_executable(benchHaloExchange benchHaloExchange.C)
target_link_libraries(benchHaloExchange PRIVATE swfParallel)
