# Charts (issue 7 section 2): gnuplot scripts (pngcairo) over result CSV/JSON; gnuplot runs at run time
# (Debian gnuplot-nox), nothing links it.
add_library(sievelab_plot STATIC
  csv_table.cpp
  gnuplot.cpp
  charts.cpp
)
target_include_directories(sievelab_plot PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(sievelab_plot PUBLIC nlohmann_json::nlohmann_json PRIVATE sievelab_io sievelab_warnings)
