# The main window, which puts the parts together (mainwindow.cpp, and mainwindow_timeline.cpp for
# its scrubbing and branching), and what it is made of: the table of actions and the help page,
# the comparison with the paper's controller, the run's files, the status line, the integrator panel, undo, manual drive, recording, presentation mode, and the
# frames it grabs for a video.
gyro_add_ui_part(window actions.cpp comparison.cpp editcommand.cpp framegrabber.cpp helppage.cpp integratorpanel.cpp
  goaltool.cpp mainwindow.cpp mainwindow_timeline.cpp manualdrive.cpp presentation.cpp recordingcontrol.cpp runfiles.cpp
  scriptcontrol.cpp statusline.cpp
  USES simulation widgets scene timeline plots recording)
