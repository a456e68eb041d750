<?xml version="1.0" encoding="UTF-8"?>
<!-- Vehicle and pedestrian types of sumodrive's background traffic, and the ego. -->
<additional>
    <vType id="car" vClass="passenger" length="4.6" width="1.85" height="1.5" minGap="2.5" accel="2.6" decel="4.5" sigma="0.5" speedFactor="1.0" speedDev="0.1" guiShape="passenger"/>
    <vType id="van" vClass="delivery" length="5.4" width="2.0" height="2.2" minGap="2.5" accel="2.2" decel="4.5" sigma="0.5" speedFactor="0.95" speedDev="0.1" guiShape="delivery"/>
    <vType id="truck" vClass="truck" length="8.5" width="2.45" height="3.3" minGap="3.0" accel="1.4" decel="4.0" sigma="0.5" speedFactor="0.9" speedDev="0.05" guiShape="truck"/>
    <vType id="bus" vClass="bus" length="11.0" width="2.5" height="3.1" minGap="3.0" accel="1.2" decel="4.0" sigma="0.5" speedFactor="0.9" speedDev="0.05" guiShape="bus"/>
    <vType id="motorcycle" vClass="motorcycle" length="2.2" width="0.8" height="1.5" minGap="2.0" accel="3.5" decel="6.0" sigma="0.5" speedFactor="1.0" speedDev="0.1" guiShape="motorcycle"/>
    <vType id="bicycle" vClass="bicycle" length="1.8" width="0.65" height="1.7" minGap="1.5" accel="1.2" decel="3.0" sigma="0.5" maxSpeed="5.5" speedDev="0.1" guiShape="bicycle"/>
    <vType id="ego" vClass="passenger" length="4.9" width="2.1" height="1.5" minGap="0.5" accel="3.5" decel="8.0" sigma="0.0" guiShape="passenger/sedan" color="200,30,30"/>
    <vType id="pedestrian" vClass="pedestrian" length="0.5" width="0.6" height="1.75" speedDev="0.1"/>
</additional>
