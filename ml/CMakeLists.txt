# sievelab_ml: datasets, learners, metrics, surrogates and process models (thesis chapters 3-6).
# Independent of Kokkos and core/: it talks to the DEM side only through tables (CSV / HDF5).
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
enable_language(C)  # FindHDF5 probes its C compiler wrapper; the top level enables CXX only
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json REQUIRED)
find_package(OpenMP COMPONENTS CXX)
find_path(SIEVELAB_LIBSVM_INCLUDE libsvm/svm.h REQUIRED)
find_library(SIEVELAB_LIBSVM_LIBRARY svm REQUIRED)
find_path(SIEVELAB_LBFGSPP_INCLUDE LBFGSB.h REQUIRED)
find_package(Boost 1.70 REQUIRED)  # header-only Boost.Math (F distribution for stepwise regression)

add_library(sievelab_ml STATIC
  atomic_write.cpp
  learner.cpp
  table.cpp
  split.cpp
  standardizer.cpp
  metrics.cpp
  roc.cpp
  linear_models.cpp
  stepwise_linear.cpp
  gpr_kernels.cpp
  active_learning.cpp
  gpr.cpp
  libsvm_learner.cpp
  decision_tree.cpp
  tree_ensembles.cpp
  knn.cpp
  discriminant.cpp
  learner_registry.cpp
  model_file.cpp
  compare.cpp
  partition_curve.cpp
  process_model.cpp
  synthetic_screen.cpp
  grid_chart.cpp
  percolation_threshold.cpp
  choking.cpp
)
target_include_directories(sievelab_ml PUBLIC ${PROJECT_SOURCE_DIR})
target_include_directories(sievelab_ml SYSTEM PRIVATE ${SIEVELAB_LIBSVM_INCLUDE} ${SIEVELAB_LBFGSPP_INCLUDE}
                           ${HDF5_C_INCLUDE_DIRS} ${Boost_INCLUDE_DIRS})
target_link_libraries(sievelab_ml
  PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
  PRIVATE ${SIEVELAB_LIBSVM_LIBRARY} ${HDF5_C_LIBRARIES} sievelab_warnings)
target_compile_definitions(sievelab_ml PRIVATE ${HDF5_C_DEFINITIONS})
if(OpenMP_CXX_FOUND)
  # Eigen's dense products and factorisations use OpenMP threads when compiled with it (GPR training).
  target_link_libraries(sievelab_ml PRIVATE OpenMP::OpenMP_CXX)
endif()
set_target_properties(sievelab_ml PROPERTIES POSITION_INDEPENDENT_CODE ON)
