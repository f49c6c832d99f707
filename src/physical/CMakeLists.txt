# Physical robots in SI units: the normalized map, sweeps, gnuplot figures.
bristlebot_stage(physical
  SOURCES robot.cpp robot_file.cpp physical_series.cpp progress_bar.cpp sweep.cpp sweep_plot.cpp gnuplot.cpp
  DEPENDS emit numerics
  LINK Threads::Threads)
