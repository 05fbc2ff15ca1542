# Picture tests: the figures and pages show what the records say (tests/pictures/*.py).
# Each script runs a small campaign (seconds), plots it with gaitopt plot, reads the PNGs back
# against the records alone (pixels where the data put them, colours, labels, tick values), and
# edits a copy of the records to see each figure follow the change; identical records must give
# identical pixels. Needs Debian's python3 with numpy and matplotlib (as gaitopt plot does).
function(gaitopt_picture_test name script)
  add_test(NAME ${name}
    COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${script}.py $<TARGET_FILE:gaitopt>
      ${CMAKE_CURRENT_BINARY_DIR}/scratch/${script})
  set_tests_properties(${name} PROPERTIES TIMEOUT 180 LABELS pictures)
endfunction()

# fronts.png: every run's feasible front, the reference point, the reference gaits and the star.
gaitopt_picture_test(PicturesFrontsDrawEachRunsFeasibleFrontWhereTheTracesSay fronts_test)
# convergence.png, final.png and ecdf.png of a sphere and a gait campaign.
gaitopt_picture_test(PicturesConvergenceFinalEcdfDrawTheTracesInRankColours campaign_test)
# transfer.png: the nominal dots, the held-out boxes and the feasible shares.
gaitopt_picture_test(PicturesTransferDrawsTransferCsv transfer_test)
# sensitivity_heatmap.png and sensitivity_ranking.png.
gaitopt_picture_test(PicturesSensitivityHeatmapAndRankingDrawSensitivityCsv sensitivity_test)
