# OCCT's config adds compile definitions to every target of the directory that
# calls find_package, so it is called here, where OCCT is used, and nowhere else.
find_package(OpenCASCADE REQUIRED COMPONENTS FoundationClasses ModelingData ModelingAlgorithms
             Visualization ApplicationFramework DataExchange)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(SQLite3 REQUIRED)
find_package(Threads REQUIRED)

# c3d::sqlite: RAII wrappers of SQLite whose errors carry SQLite's code (the
# journal's store and the gradebook use it).
c3d_add_library(sqlite SOURCES src/sqlite/sqlite_db.cpp)
target_link_libraries(c3d_sqlite PUBLIC SQLite::SQLite3)

# c3d::journal: records, their stores (SQLite, JSON Lines), digests and
# validation. It knows nothing of the construction: the journal files that
# follow one (replay, checkpoints and the recorder, copy and summary that use
# them, activity) are part of core, which links the journal publicly.
file(GLOB C3D_JOURNAL_SOURCES CONFIGURE_DEPENDS src/journal/*.cpp)
set(C3D_JOURNAL_REPLAY_SOURCES src/journal/activity.cpp src/journal/checkpoint_maker.cpp
    src/journal/journal_copy.cpp src/journal/journal_recorder.cpp src/journal/replay.cpp
    src/journal/session_summary.cpp)
list(TRANSFORM C3D_JOURNAL_REPLAY_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
list(REMOVE_ITEM C3D_JOURNAL_SOURCES ${C3D_JOURNAL_REPLAY_SOURCES})
c3d_add_library(journal SOURCES ${C3D_JOURNAL_SOURCES})
# Only the file that names recorders knows the version, so a new version
# recompiles one file.
set_source_files_properties(src/journal/recording_provenance.cpp PROPERTIES
  COMPILE_DEFINITIONS C3D_VERSION="${PROJECT_VERSION}")
target_link_libraries(c3d_journal
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE c3d::sqlite OpenSSL::Crypto Threads::Threads)

file(GLOB C3D_CORE_SOURCES CONFIGURE_DEPENDS src/*.cpp src/geometry/*.cpp src/ops/*.cpp
     src/interaction/*.cpp)
c3d_add_library(core SOURCES ${C3D_CORE_SOURCES} ${C3D_JOURNAL_REPLAY_SOURCES})
target_include_directories(c3d_core SYSTEM PUBLIC ${OpenCASCADE_INCLUDE_DIR})
target_link_libraries(c3d_core
  PUBLIC c3d::journal Eigen3::Eigen nlohmann_json::nlohmann_json
         TKernel TKMath TKG2d TKG3d TKGeomBase TKBRep TKGeomAlgo TKTopAlgo TKPrim TKBO TKBool
         TKShHealing TKOffset TKMesh TKXSBase TKSTEP TKSTEPBase TKSTEPAttr TKSTEP209 TKSTL
  PRIVATE OpenSSL::Crypto Threads::Threads)

find_package(CLI11 REQUIRED)
c3d_add_executable(c3d tools/c3d_main.cpp tools/eval_command.cpp tools/export_command.cpp
                       tools/replay_command.cpp tools/journal_command.cpp
                       tools/ops_command.cpp)
target_link_libraries(c3d PRIVATE c3d::core CLI11::CLI11)
