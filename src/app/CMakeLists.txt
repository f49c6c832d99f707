# The applications: a paper's errata and notation for the models that declare
# them (`errata NAME`); the bristle-bot paper in src/app/bristlebot/.
bristlebot_stage(app
  SOURCES application.cpp bristlebot/paper_errata.cpp bristlebot/paper_notation.cpp
  DEPENDS emit)
