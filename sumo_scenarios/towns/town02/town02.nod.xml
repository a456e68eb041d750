<?xml version="1.0" encoding="UTF-8"?>
<nodes>
    <node id="j00" x="0.00" y="0.00" type="priority"/>
    <node id="j01" x="0.00" y="95.00" type="allway_stop"/>
    <node id="j02" x="0.00" y="200.00" type="priority"/>
    <node id="j10" x="70.00" y="0.00" type="traffic_light"/>
    <node id="j11" x="70.00" y="95.00" type="traffic_light"/>
    <node id="j12" x="70.00" y="200.00" type="traffic_light"/>
    <node id="j20" x="135.00" y="0.00" type="traffic_light"/>
    <node id="j21" x="135.00" y="95.00" type="traffic_light"/>
    <node id="j22" x="135.00" y="200.00" type="priority"/>
    <node id="j30" x="200.00" y="0.00" type="priority"/>
    <node id="j31" x="200.00" y="95.00" type="traffic_light"/>
    <node id="j32" x="200.00" y="200.00" type="priority"/>
</nodes>
