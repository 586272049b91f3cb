# Benchmarks: programs printing JSON (never run as tests). bench/run_benchmarks.sh runs them and
# the peers (Orekit, NRLMSISE-00 C code) in one run.
foreach(name bench_propagator bench_gravity bench_nrlmsise00 bench_atomic_oxygen bench_atmosphere bench_jb2008
             bench_sgp4 bench_torques bench_lifetime)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE satforge::satforge)
  target_compile_options(${name} PRIVATE -O3)
endforeach()
