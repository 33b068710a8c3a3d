# Small widgets and dialogs the other parts share: the parameter sliders, labels, the colours of
# the 3D view and its key, the About dialog, the translated names of parameters and presets.
gyro_add_ui_part(widgets aboutdialog.cpp elidedlabel.cpp goaldrawing.cpp parameterpanel.cpp scenekey.cpp screenfit.cpp statusmessage.cpp translation.cpp
  wheelguard.cpp)
