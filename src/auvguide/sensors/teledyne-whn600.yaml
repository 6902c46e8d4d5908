name: teledyne-whn600
kind: dvl
vehicle: rexrov2
description: 600 kHz work-class DVL (Teledyne RDI Workhorse Navigator 600), the class of a RexROV 2's DVL
parameters:
  rate:
    value: 5
    unit: Hz
    source: Workhorse Navigator ping rate, a few Hz at mid altitude (5 Hz chosen)
    assumption: true
  noise_fraction:
    value: 0.2
    unit: "%"
    source: Teledyne RDI Workhorse Navigator datasheet, long-term accuracy +-0.2 % of speed
    note: the datasheet's long-term accuracy, taken as the std of each ping's white noise
    assumption: true
  noise_floor:
    value: 0.1
    unit: cm/s
    source: Teledyne RDI Workhorse Navigator datasheet, long-term accuracy +-0.1 cm/s
    assumption: true
  min_altitude:
    value: 0.7
    unit: m
    source: Teledyne RDI Workhorse Navigator 600 datasheet, minimum altitude
    assumption: true
  max_altitude:
    value: 90
    unit: m
    source: Teledyne RDI Workhorse Navigator 600 datasheet, maximum altitude
    assumption: true
  water_track_noise_fraction:
    value: 0.3
    unit: "%"
    source: water-track (velocity through the water, relative to a layer below the transducer) accuracy taken as 1.5 times the bottom track's, not on the datasheet
    assumption: true
  water_track_noise_floor:
    value: 0.2
    unit: cm/s
    source: water-track accuracy floor taken as twice the bottom track's, not on the datasheet
    assumption: true
