# What any sweep or figure uses: rendering gnuplot scripts to SVG/PNG through
# the one output writer, a progress bar, work spread over child processes. (The paper's physical robot and its
# frequency sweeps are in src/app/bristlebot/.)
bristlebot_stage(physical
  SOURCES progress_bar.cpp gnuplot.cpp process_map.cpp
  DEPENDS emit)
