# The weather presets, as data for the renderer. split: training (the paper's four training
# weathers: everything a policy learns from), new (the paper's two test weathers: final tables
# only) or validation (CARLA's eight other presets: for choosing recipes and checkpoints, never
# for training). The six of the paper were set by eye; the validation ones are derived from
# CARLA's own preset parameters by harness/maps/weathergen.py (interpolating between training
# weathers only; a test checks these entries against it).
# sun_elevation_deg: above the horizon, -90..90; sun_azimuth_deg: compass bearing the sunlight
# comes from, 0..360 (0 = north, 90 = east). Colours are linear-ish RGB 0-255. sun_intensity: >= 0
# (1 = full sunlight); ambient: 0-1. fog_density: per metre, >= 0 (extinction of
# exp(-density * depth)); rain_intensity, wetness, cloudiness: 0-1. harness/core/config.py checks
# every value against these ranges, and refuses a name given twice.
ClearNoon:
  split: training
  sun_elevation_deg: 68.0
  sun_azimuth_deg: 160.0
  sun_color: [255, 250, 240]
  sun_intensity: 1.0
  ambient: 0.42
  sky_zenith: [70, 125, 205]
  sky_horizon: [175, 205, 235]
  cloudiness: 0.1
  fog_density: 0.0008
  fog_color: [200, 215, 230]
  rain_intensity: 0.0
  wetness: 0.0
ClearSunset:
  split: training
  sun_elevation_deg: 8.0
  sun_azimuth_deg: 255.0
  sun_color: [255, 170, 95]
  sun_intensity: 0.9
  ambient: 0.3
  sky_zenith: [60, 80, 150]
  sky_horizon: [250, 160, 90]
  cloudiness: 0.2
  fog_density: 0.002
  fog_color: [235, 165, 120]
  rain_intensity: 0.0
  wetness: 0.0
WetNoon:
  split: training
  sun_elevation_deg: 62.0
  sun_azimuth_deg: 170.0
  sun_color: [240, 240, 240]
  sun_intensity: 0.75
  ambient: 0.42
  sky_zenith: [110, 140, 180]
  sky_horizon: [185, 200, 215]
  cloudiness: 0.45
  fog_density: 0.002
  fog_color: [190, 200, 210]
  rain_intensity: 0.0
  wetness: 0.85
HardRainNoon:
  split: training
  sun_elevation_deg: 60.0
  sun_azimuth_deg: 170.0
  sun_color: [200, 205, 210]
  sun_intensity: 0.3
  ambient: 0.5
  sky_zenith: [95, 100, 110]
  sky_horizon: [140, 145, 150]
  cloudiness: 0.95
  fog_density: 0.012
  fog_color: [135, 140, 145]
  rain_intensity: 0.9
  wetness: 1.0
SoftRainSunset:
  split: new
  sun_elevation_deg: 10.0
  sun_azimuth_deg: 250.0
  sun_color: [235, 150, 110]
  sun_intensity: 0.55
  ambient: 0.33
  sky_zenith: [85, 80, 115]
  sky_horizon: [205, 135, 110]
  cloudiness: 0.7
  fog_density: 0.006
  fog_color: [175, 130, 115]
  rain_intensity: 0.35
  wetness: 0.6
WetSunset:
  split: new
  sun_elevation_deg: 6.0
  sun_azimuth_deg: 260.0
  sun_color: [255, 150, 80]
  sun_intensity: 0.85
  ambient: 0.28
  sky_zenith: [55, 70, 135]
  sky_horizon: [245, 140, 75]
  cloudiness: 0.35
  fog_density: 0.003
  fog_color: [220, 145, 100]
  rain_intensity: 0.0
  wetness: 0.9
CloudyNoon:
  split: validation
  sun_elevation_deg: 68.0
  sun_azimuth_deg: 160.0
  sun_color: [223, 224, 223]
  sun_intensity: 0.5947
  ambient: 0.4663
  sky_zenith: [84, 111, 150]
  sky_horizon: [155, 170, 186]
  cloudiness: 0.5921
  fog_density: 0.00304
  fog_color: [162, 172, 181]
  rain_intensity: 0.0
  wetness: 0.0
WetCloudyNoon:
  split: validation
  sun_elevation_deg: 68.0
  sun_azimuth_deg: 160.0
  sun_color: [223, 224, 223]
  sun_intensity: 0.5947
  ambient: 0.4663
  sky_zenith: [84, 111, 150]
  sky_horizon: [155, 170, 186]
  cloudiness: 0.5921
  fog_density: 0.00304
  fog_color: [162, 172, 181]
  rain_intensity: 0.0
  wetness: 0.85
MidRainyNoon:
  split: validation
  sun_elevation_deg: 68.0
  sun_azimuth_deg: 160.0
  sun_color: [223, 224, 223]
  sun_intensity: 0.5947
  ambient: 0.4663
  sky_zenith: [84, 111, 150]
  sky_horizon: [155, 170, 186]
  cloudiness: 0.5921
  fog_density: 0.00304
  fog_color: [162, 172, 181]
  rain_intensity: 0.54
  wetness: 1.0
SoftRainNoon:
  split: validation
  sun_elevation_deg: 68.0
  sun_azimuth_deg: 160.0
  sun_color: [246, 243, 235]
  sun_intensity: 0.8895
  ambient: 0.4326
  sky_zenith: [74, 121, 190]
  sky_horizon: [169, 196, 222]
  cloudiness: 0.2342
  fog_density: 0.00304
  fog_color: [190, 203, 217]
  rain_intensity: 0.27
  wetness: 0.85
CloudySunset:
  split: validation
  sun_elevation_deg: 8.0
  sun_azimuth_deg: 255.0
  sun_color: [223, 190, 162]
  sun_intensity: 0.5353
  ambient: 0.3331
  sky_zenith: [68, 79, 113]
  sky_horizon: [168, 133, 105]
  cloudiness: 0.6342
  fog_density: 0.004
  fog_color: [160, 133, 116]
  rain_intensity: 0.0
  wetness: 0.0
WetCloudySunset:
  split: validation
  sun_elevation_deg: 8.0
  sun_azimuth_deg: 255.0
  sun_color: [223, 190, 162]
  sun_intensity: 0.5353
  ambient: 0.3331
  sky_zenith: [68, 79, 113]
  sky_horizon: [168, 133, 105]
  cloudiness: 0.6342
  fog_density: 0.002
  fog_color: [160, 133, 116]
  rain_intensity: 0.0
  wetness: 0.85
MidRainSunset:
  split: validation
  sun_elevation_deg: 8.0
  sun_azimuth_deg: 255.0
  sun_color: [223, 190, 162]
  sun_intensity: 0.5353
  ambient: 0.3331
  sky_zenith: [68, 79, 113]
  sky_horizon: [168, 133, 105]
  cloudiness: 0.6342
  fog_density: 0.004
  fog_color: [160, 133, 116]
  rain_intensity: 0.54
  wetness: 1.0
HardRainSunset:
  split: validation
  sun_elevation_deg: 8.0
  sun_azimuth_deg: 255.0
  sun_color: [200, 205, 210]
  sun_intensity: 0.27
  ambient: 0.3571
  sky_zenith: [74, 78, 86]
  sky_horizon: [109, 113, 117]
  cloudiness: 0.95
  fog_density: 0.012
  fog_color: [105, 109, 113]
  rain_intensity: 0.9
  wetness: 1.0
