<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="j00" x="0.00" y="0.00" type="priority"/>
    <node id="j01" x="0.00" y="110.00" type="allway_stop"/>
    <node id="j02" x="0.00" y="220.00" type="traffic_light"/>
    <node id="j03" x="0.00" y="330.00" type="priority"/>
    <node id="j10" x="100.00" y="0.00" type="traffic_light"/>
    <node id="j11" x="100.00" y="110.00" type="traffic_light"/>
    <node id="j12" x="100.00" y="220.00" type="traffic_light"/>
    <node id="j13" x="100.00" y="330.00" type="traffic_light"/>
    <node id="j20" x="200.00" y="0.00" type="priority"/>
    <node id="j21" x="200.00" y="110.00" type="traffic_light"/>
    <node id="j22" x="200.00" y="220.00" type="traffic_light"/>
    <node id="j23" x="200.00" y="330.00" type="priority"/>
    <node id="j30" x="300.00" y="0.00" type="traffic_light"/>
    <node id="j31" x="300.00" y="110.00" type="traffic_light"/>
    <node id="j32" x="300.00" y="220.00" type="traffic_light"/>
    <node id="j33" x="300.00" y="330.00" type="traffic_light"/>
    <node id="j40" x="400.00" y="0.00" type="priority"/>
    <node id="j41" x="400.00" y="110.00" type="traffic_light"/>
    <node id="j42" x="400.00" y="220.00" type="allway_stop"/>
    <node id="j43" x="400.00" y="330.00" type="priority"/>
</nodes>
