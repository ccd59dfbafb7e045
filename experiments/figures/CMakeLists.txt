# Everything drawn or written for a reader: plots, snapshot series and
# panels (through the render module, loaded at run time), report.md, the
# summary table, films (animated PNGs, MP4 through ffmpeg) and the
# drawing-cost probe.
add_library(hopperlab_figures STATIC
  AccuracyReport.cpp
  AngleFigures.cpp
  AngleReport.cpp
  AnimatedPng.cpp
  DrawCost.cpp
  FactorialFigures.cpp
  FactorialReport.cpp
  FrameCapture.cpp
  Mp4Film.cpp
  OptimizeFigures.cpp
  OptimumPlot.cpp
  PlotFigures.cpp
  PlotWriter.cpp
  ReferenceFlowrates.cpp
  Report.cpp
  RunReport.cpp
  SnapshotFigures.cpp
  VelocityDensityPlot.cpp)
target_link_libraries(hopperlab_figures PUBLIC hopperlab_results hopperlab_render_loader)
