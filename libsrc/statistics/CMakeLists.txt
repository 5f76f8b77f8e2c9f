# Statistics of post-processed tables: averages over realizations, weighted linear
# and stretched-exponential fits (GSL), chi-square goodness of fit, the paper's delta-y hat
# (Eq 15), plain-table reading, the Schwager-Poeschel restitution series, postFit's input
# (columns chosen by name from plain tables, postFitData). No printing, no files written: the
# utilities (postFit, restitutionCurve) do that.
add_library(packFoamStatistics plainTable.C realizationAverage.C weightedLinearFit.C
  stretchedExponentialFit.C goodnessOfFit.C relativeAmplitude.C restitutionSeries.C
  postFitData.C)
target_include_directories(packFoamStatistics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(packFoamStatistics PUBLIC packFoamCore GSL::gsl)
