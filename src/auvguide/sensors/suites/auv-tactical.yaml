name: auv-tactical
description: >-
  The same AUV with a tactical-grade FOG IMU (KVH 1775) and a FOG gyrocompass heading; the same
  DVL, pressure sensor and GNSS.
imu: kvh-1775
dvl: teledyne-whn600
depth: survey-pressure
heading: fog-gyrocompass
gnss: gnss
