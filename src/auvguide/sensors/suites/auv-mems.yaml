name: auv-mems
description: >-
  A survey AUV (REMUS 100 class) with a MEMS IMU and magnetic AHRS heading, a 600 kHz DVL
  (Teledyne WHN 600), a survey pressure sensor and GNSS at the surface.
imu: xsens-mti-1
dvl: teledyne-whn600
depth: survey-pressure
heading: ahrs-magnetic
gnss: gnss
