name: rov-tactical
description: >-
  The same ROV with a tactical-grade FOG IMU (KVH 1775) and a FOG gyrocompass heading instead
  of the MEMS unit and the magnetic AHRS; the same DVL, depth sensor and USBL.
imu: kvh-1775
dvl: waterlinked-a50
depth: bar30
heading: fog-gyrocompass
usbl: usbl
