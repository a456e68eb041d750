<?xml version="1.0" encoding="UTF-8"?>
<edges>
    <edge id="j00_j10" from="j00" to="j10" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j10_j00" from="j10" to="j00" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j00_j01" from="j00" to="j01" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j01_j00" from="j01" to="j00" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j01_j11" from="j01" to="j11" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j11_j01" from="j11" to="j01" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j01_j02" from="j01" to="j02" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j02_j01" from="j02" to="j01" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j02_j12" from="j02" to="j12" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j12_j02" from="j12" to="j02" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j10_j20" from="j10" to="j20" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j20_j10" from="j20" to="j10" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j10_j11" from="j10" to="j11" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j11_j10" from="j11" to="j10" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j11_j21" from="j11" to="j21" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j21_j11" from="j21" to="j11" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j11_j12" from="j11" to="j12" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j12_j11" from="j12" to="j11" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j12_j22" from="j12" to="j22" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j22_j12" from="j22" to="j12" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j20_j30" from="j20" to="j30" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j30_j20" from="j30" to="j20" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j20_j21" from="j20" to="j21" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j21_j20" from="j21" to="j20" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j21_j31" from="j21" to="j31" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j31_j21" from="j31" to="j21" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j21_j22" from="j21" to="j22" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j22_j21" from="j22" to="j21" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j22_j32" from="j22" to="j32" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j32_j22" from="j32" to="j22" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j30_j31" from="j30" to="j31" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j31_j30" from="j31" to="j30" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j31_j32" from="j31" to="j32" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
    <edge id="j32_j31" from="j32" to="j31" numLanes="1" speed="8.33" priority="2" width="3.5" type="street"/>
</edges>
