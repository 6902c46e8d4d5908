name: rov-mems
description: >-
  A small inspection ROV's navigation (BlueROV2 class): MEMS IMU and magnetic AHRS heading,
  Water Linked A50 DVL, Bar30 depth, a USBL fix from the surface.
imu: xsens-mti-1
dvl: waterlinked-a50
depth: bar30
heading: ahrs-magnetic
usbl: usbl
