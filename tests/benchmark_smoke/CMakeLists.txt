# Benchmark smoke tests: the benchmark programs and scenes (examples/
# benchmarks, examples/scenes/benchmarks, error_vs_runtime.prm) run small;
# they check that a run finishes and writes its file, never a time.
set(_scenes ${MESHBLEND_SCENES})
set(_out ${MESHBLEND_SCENE_OUT})
set(_benchmarks ${PROJECT_SOURCE_DIR}/examples/benchmarks)
set(_csv_dir ${MESHBLEND_TEST_DIR}/benchmarks)
set(_expect_outputs ${MESHBLEND_HARNESS}/expect_outputs.sh)

meshblend_test(NAME benchmark-smoke.shape_function_throughput
  LABEL benchmark-smoke TIMEOUT 300
  COMMAND shape_function_throughput --cells 8
    --csv ${_csv_dir}/shape_function_throughput.csv)
meshblend_test(NAME benchmark-smoke.assembly_benchmark
  LABEL benchmark-smoke TIMEOUT 300
  COMMAND ${_expect_outputs} ${_csv_dir} "assembly_benchmark.csv"
    $<TARGET_FILE:assembly_benchmark> --cells 16 --repeats 1
    --csv ${_csv_dir}/assembly_benchmark.csv)

# Instruction counts (callgrind) of the shape-function kernel and of a small
# hybrid assembly: regressions show without wall-clock noise.
meshblend_test(NAME benchmark-smoke.instruction_counts
  LABEL benchmark-smoke TIMEOUT 300
  COMMAND ${MESHBLEND_HARNESS}/instruction_counts.sh
    ${_csv_dir}/instruction_counts.csv
    $<TARGET_FILE:shape_function_throughput> ${MESHBLEND_PROGRAM}
    ${MESHBLEND_TEST_DATA}/instruction_count_scene.prm)

# The strong-scaling benchmark, small: two levels on one and two ranks.
meshblend_test(NAME benchmark-smoke.strong_scaling
  LABEL benchmark-smoke TIMEOUT 300 PROCESSORS 2
  COMMAND ${_expect_outputs} ${_csv_dir} "strong_scaling.csv"
    ${_benchmarks}/strong_scaling.sh ${MESHBLEND_PROGRAM}
    ${_scenes}/benchmarks/strong_scaling.prm
    ${_csv_dir}/strong_scaling.csv "1 2"
    --set Mesh/Refinements=2)

# The memory-per-rank benchmark, small: one level on one and two ranks.
meshblend_test(NAME benchmark-smoke.memory_per_rank
  LABEL benchmark-smoke TIMEOUT 300 PROCESSORS 2
  COMMAND ${_expect_outputs} ${_csv_dir} "memory_per_rank.csv"
    ${_benchmarks}/memory_per_rank.sh ${MESHBLEND_PROGRAM}
    ${_scenes}/benchmarks/strong_scaling.prm
    ${_csv_dir}/memory_per_rank.csv "1 2"
    --set Mesh/Refinements=1)

# The memory timeline, small: one level of the AMG scaling scene.
meshblend_test(NAME benchmark-smoke.memory_timeline
  LABEL benchmark-smoke TIMEOUT 300
  COMMAND ${_expect_outputs} ${_csv_dir} "memory_timeline.csv"
    ${_benchmarks}/memory_timeline.sh ${MESHBLEND_PROGRAM}
    ${_scenes}/benchmarks/amg_scaling.prm
    ${_csv_dir}/memory_timeline.csv --set Mesh/Refinements=1)

# The solver comparison, small: AMG sweeps 2 and 6, direct MUMPS and KLU.
meshblend_test(NAME benchmark-smoke.solver_settings
  LABEL benchmark-smoke TIMEOUT 300
  COMMAND ${_expect_outputs} ${_csv_dir} "solver_settings.csv"
    ${_benchmarks}/solver_settings.sh ${MESHBLEND_PROGRAM}
    ${_scenes}/benchmarks/amg_scaling.prm
    ${_csv_dir}/solver_settings.csv
    "Solver/AMG smoother sweeps=2;Solver/AMG smoother sweeps=6;Solver/Type=direct&Solver/Direct solver=klu;Solver/Type=direct"
    --set Mesh/Refinements=1)

# The error-vs-run-time benchmark, small: two levels, two repeats.
meshblend_test(NAME benchmark-smoke.error_vs_runtime
  LABEL benchmark-smoke TIMEOUT 300
  COMMAND ${_expect_outputs} ${_out}/error_vs_runtime
    "error_vs_runtime.csv error_vs_runtime.png summary.json"
    ${MESHBLEND_PROGRAM} ${_scenes}/error_vs_runtime.prm --quiet
      --set Mesh/Refinements=2 --set "Output/Timing repeats=2"
      --output ${_out}/error_vs_runtime)

# The AMG scaling benchmark, small: its first two levels (1.7e4 and 6.6e4
# DoFs) must run and write convergence.csv with iterations and memory.
meshblend_test(NAME benchmark-smoke.amg_scaling
  LABEL benchmark-smoke TIMEOUT 300
  COMMAND ${_expect_outputs} ${_out}/amg_scaling "convergence.csv summary.json"
    ${MESHBLEND_PROGRAM} ${_scenes}/benchmarks/amg_scaling.prm --quiet
      --set Mesh/Refinements=2 --output ${_out}/amg_scaling)
