# Plugin tests: LIGGGHTS-free unit tests of the plugin's maths, and small LIGGGHTS runs
# of liggghts_fdem on dimer-lattice packings written by the tests themselves.
# With FDEM_BUILD_PLUGIN=OFF (the sanitizer build, tests/sanitize.sh) liggghts_plugin/ is
# not configured: its LIGGGHTS-free helpers are built here from the one source list,
# liggghts_plugin/plugin_math.cmake, and the LIGGGHTS runs are skipped.
if(NOT TARGET fdem_plugin_math)
  include(${PROJECT_SOURCE_DIR}/liggghts_plugin/plugin_math.cmake)
  fdem_add_plugin_math()
endif()
add_library(fdem_test_packing STATIC test_packing.cpp)
target_link_libraries(fdem_test_packing PUBLIC fdem_core)
target_include_directories(fdem_test_packing PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(fdem_make_test_packing make_test_packing.cpp)
target_link_libraries(fdem_make_test_packing PRIVATE fdem_test_packing)

add_executable(test_plugin_math test_box_servo.cpp test_servo_oscillation.cpp test_critical_timestep.cpp test_run_settings.cpp
  test_sample_values.cpp test_packing_writers.cpp test_restart_seal.cpp test_block_log_filter.cpp)
target_link_libraries(test_plugin_math PRIVATE fdem_plugin_math fdem_test_packing GTest::gtest_main)
# test_run_settings.cpp reads input_scripts/ (the settings the scripts define).
target_compile_definitions(test_plugin_math PRIVATE FDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(test_plugin_math)

if(TARGET liggghts_fdem)
  add_executable(test_plugin_runs test_plugin_runs.cpp test_disc_path.cpp test_rigid2d.cpp
                 test_restart_files.cpp test_neighbor_trigger.cpp test_vtk_series.cpp test_loading_runs.cpp
                 integrator_runs.cpp
                 run_helpers.cpp)
  # test_vtk_series.cpp reads the ParaView series with VTK's own readers.
  target_link_libraries(test_plugin_runs PRIVATE fdem_test_packing fdem_core fdem_study fdem_paraview
                        GTest::gtest_main)
  target_compile_definitions(test_plugin_runs PRIVATE
    FDEM_DRIVER="$<TARGET_FILE:liggghts_fdem>"
    FDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FDEM_TEST_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/plugin_runs"
    FDEM_FOURIER_GEN="$<TARGET_FILE:fourier_gen>")
  add_dependencies(test_plugin_runs liggghts_fdem fourier_gen)
  # Each case is a LIGGGHTS run of seconds to a minute on up to 2 ranks: run them one at
  # a time. PluginMain produces the consolidated sample and restart files the others use.
  set(cases PluginMain.ConsolidateAndShear PluginShear.FrictionlessShearIsMuchWeaker
      PluginShear.SameCurveOnOneAndTwoRanks PluginRestart.ResumedShearContinuesTheCurve
      PluginStress.EqualsOfflineReductionOfStockContactDump PluginStress.VirialFormEqualsContactSum
      PluginInsert.ExactPositionsOnOneRank PluginInsert.ExactPositionsOnTwoRanks
      PluginInsert.MalformedFileNamesFileAndLine PluginInsert.RefusesAPackingThatCheckRejects
      PluginBiaxial.AffineRemapIsExact
      PluginMultisphere.BodyMigratingAtPeriodicCornerKeepsItsSpheres
      PluginRestart.EveryShearRestartReadsBack PluginRestart.ResumedRigid2dShearIsTheSameRun
      PluginRestart.ResumedMultisphereShearIsTheSameRun PluginRestart.ResumedDiscShearIsTheSameRun
      PluginRestart.DamagedRestartIsRefusedNamingTheFile
      PluginRestart.AResumeOfAnotherRunIsRefusedNamingTheSetting PluginNeighborTrigger.NoContactIsEverMissed
      PluginNeighborTrigger.AfterUnfixLammpsChecksTheDistanceAgain
      PluginNeighborTrigger.PlanarBuildGivesLiggghtsOwnBitsOnOneAndTwoRanks
      PluginNeighborTrigger.ListsTheRowsCannotBuildAreLeftToLiggghts
      PluginNeighborTrigger.AnAtomOutOfThePlaneGetsTheFullStencil
      PluginSettings.BadSettingRefusedBeforeTheFirstStep
      PluginSettings.ShearServoGainFollowsTheTimeStepFactor
      PluginBench.BenchInputRunsEveryStageWithTheStudysServoGain
      PluginContactLoop.LeanLoopGivesThePackagedLoopsBitsOnOneAndTwoRanks
      PluginContactLoop.OtherModelsRunThePackagedLoop
      PluginContactLoop.LeanLoopGivesThePackagedLoopsBitsWithTwoAtomTypes
      PluginPacking.ThicknessAndDensityComeFromThePacking PluginPacking.RecordFromThePackingFolder
      PluginFailures.TimeStepAboveTheCriticalStepStops PluginFailures.OscillatingServoStops
      PluginFailures.ErrorOnOneRankIsPrintedBeforeTheAbort
      PluginFailures.ShearFasterThanQuasiStaticStops
      DiscPath.DiscsAndMultisphereGiveTheSameSample DiscPath.DiscsStayInThePlane
      DiscPath.DiscsOnOneAndTwoRanksAgree DiscPath.ResumedDiscShearContinuesTheCurve
      DiscPath.DiscsRefuseAPackingOfClumps
      Rigid2d.DiffersFromMultisphereAsRealisationsDo Rigid2d.SpheresStayInThePlane
      Rigid2d.ResumedShearContinuesTheCurve Rigid2d.TheBodyTablesOrderKeepsEveryBit
      PluginVtk.Rigid2dSeriesIsTheShearsStateOnOneAndTwoRanks
      PluginVtk.DiscSeriesIsTheShearsStateOnOneAndTwoRanks
      PluginVtk.ASeriesWithoutThePackingFolderIsRefused
      PluginLoading.DrainedLoadingIsTheFormerShearCommand
      PluginLoading.UndrainedShearKeepsTheAreaAndResumesOnlyUndrained
      PluginLoading.CyclicLoadingRunsItsCyclesDrainedAndUndrained)
  # A TEST of the files missing from the list would never run: refuse to configure.
  set(declared "")
  foreach(src test_plugin_runs.cpp test_disc_path.cpp test_rigid2d.cpp test_restart_files.cpp test_neighbor_trigger.cpp
          test_vtk_series.cpp test_loading_runs.cpp)
    file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/${src} found REGEX "^TEST\\([A-Za-z0-9_]+, *[A-Za-z0-9_]+\\)")
    # Only the TEST(...) part: the rest of a line may hold a ';', a CMake list separator.
    string(REGEX MATCHALL "TEST\\([A-Za-z0-9_]+, *[A-Za-z0-9_]+\\)" names "${found}")
    list(APPEND declared ${names})
  endforeach()
  foreach(line ${declared})
    string(REGEX REPLACE "^TEST\\(([A-Za-z0-9_]+), *([A-Za-z0-9_]+)\\).*" "\\1.\\2" name "${line}")
    if(NOT name IN_LIST cases)
      message(FATAL_ERROR "tests/plugin/CMakeLists.txt: ${name} is declared but not in the list of cases")
    endif()
  endforeach()
  foreach(case ${cases})
    add_test(NAME ${case} COMMAND test_plugin_runs --gtest_filter=${case})
    set_tests_properties(${case} PROPERTIES LABELS "long;plugin" RUN_SERIAL TRUE TIMEOUT 600)
  endforeach()
  set_tests_properties(PluginMain.ConsolidateAndShear PROPERTIES FIXTURES_SETUP plugin_main)
  # The refusal resumes the rigid2d series run's consolidated.restart.
  set_tests_properties(PluginVtk.Rigid2dSeriesIsTheShearsStateOnOneAndTwoRanks PROPERTIES FIXTURES_SETUP vtk_series)
  set_tests_properties(PluginVtk.ASeriesWithoutThePackingFolderIsRefused PROPERTIES FIXTURES_REQUIRED vtk_series)
  set_tests_properties(PluginShear.FrictionlessShearIsMuchWeaker
      PluginShear.SameCurveOnOneAndTwoRanks PluginRestart.ResumedShearContinuesTheCurve
      PluginStress.EqualsOfflineReductionOfStockContactDump PluginStress.VirialFormEqualsContactSum
      PluginFailures.OscillatingServoStops PluginFailures.ShearFasterThanQuasiStaticStops
      PluginSettings.ShearServoGainFollowsTheTimeStepFactor
      PluginBench.BenchInputRunsEveryStageWithTheStudysServoGain
      PluginContactLoop.OtherModelsRunThePackagedLoop
      PROPERTIES FIXTURES_REQUIRED plugin_main)
endif()

# The command line's -var options and the error path of liggghts_fdem (fdem/check_settings,
# liggghts_plugin/liggghts_interposed.cpp): runs that stop within a second.
if(TARGET liggghts_fdem)
  add_library(fdem_fixed_time SHARED fixed_time.cpp)
  add_executable(test_settings_runs test_settings_runs.cpp run_helpers.cpp)
  target_link_libraries(test_settings_runs PRIVATE fdem_core GTest::gtest_main)
  target_compile_definitions(test_settings_runs PRIVATE
    FDEM_DRIVER="$<TARGET_FILE:liggghts_fdem>"
    FDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FDEM_TEST_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/plugin_runs"
    FDEM_FIXED_TIME_LIB="$<TARGET_FILE:fdem_fixed_time>")
  add_dependencies(test_settings_runs liggghts_fdem fdem_fixed_time)
  gtest_discover_tests(test_settings_runs PROPERTIES LABELS plugin RUN_SERIAL TRUE TIMEOUT 120)

  # fdem/run_blocks's steady condition, on an empty box.
  add_executable(test_run_blocks test_run_blocks.cpp run_helpers.cpp)
  target_link_libraries(test_run_blocks PRIVATE fdem_core GTest::gtest_main)
  target_compile_definitions(test_run_blocks PRIVATE
    FDEM_DRIVER="$<TARGET_FILE:liggghts_fdem>"
    FDEM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    FDEM_TEST_WORKDIR="${CMAKE_CURRENT_BINARY_DIR}/plugin_runs")
  add_dependencies(test_run_blocks liggghts_fdem)
  gtest_discover_tests(test_run_blocks PROPERTIES LABELS plugin RUN_SERIAL TRUE TIMEOUT 120)
endif()
