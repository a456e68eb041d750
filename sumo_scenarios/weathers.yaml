# The six weather presets of the paper, as data for the renderer.
# sun_elevation_deg: above the horizon; sun_azimuth_deg: compass bearing the sunlight comes from
# (0 = north, 90 = east). Colours are linear-ish RGB 0-255. fog_density: per metre (extinction of
# exp(-density * depth)); rain_intensity, wetness, cloudiness: 0-1.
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
