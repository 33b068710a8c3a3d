# The live plots, the instruments, the energy panel, and the figures of a run and of a sweep.
gyro_add_ui_part(plots energypanel.cpp figures.cpp instruments.cpp plotexport.cpp plotpanel.cpp sweepfigures.cpp
  userplot.cpp USES timeline widgets)
