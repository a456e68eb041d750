<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T07:02:20.334800+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/sumo_scenarios/towns/town02/town02.nod.xml"/>
        <edge-files value="/work/main/sumo_scenarios/towns/town02/town02.edg.xml"/>
    </input>

    <output>
        <output-file value="/tmp/tmpl36sjxfw/town02.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <building_defaults>
        <default.sidewalk-width value="2.5"/>
        <default.junctions.radius value="6"/>
    </building_defaults>

    <tls_building>
        <tls.cycle.time value="60"/>
        <tls.yellow.time value="3"/>
        <tls.default-type value="static"/>
    </tls_building>

    <junctions>
        <no-turnarounds value="true"/>
        <junctions.corner-detail value="6"/>
        <junctions.limit-turn-speed value="5.5"/>
    </junctions>

    <pedestrian>
        <sidewalks.guess value="true"/>
        <sidewalks.guess.max-speed value="14"/>
        <crossings.guess value="true"/>
        <walkingareas value="true"/>
    </pedestrian>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="6" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,200.00,200.00" origBoundary="0.00,0.00,200.00,200.00" projParameter="!"/>

    <edge id=":j00_0" function="internal">
        <lane id=":j00_0_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="-1.75,6.00 -1.27,2.61 0.19,0.19 2.61,-1.27 6.00,-1.75"/>
    </edge>
    <edge id=":j00_1" function="internal">
        <lane id=":j00_1_0" index="0" disallow="pedestrian" speed="5.80" length="1.77" width="3.50" shape="6.00,1.75 4.25,2.00"/>
    </edge>
    <edge id=":j00_2" function="internal">
        <lane id=":j00_2_0" index="0" disallow="pedestrian" speed="5.80" length="5.09" width="3.50" shape="4.25,2.00 4.14,2.02 2.81,2.81 2.02,4.14 1.75,6.00"/>
    </edge>
    <edge id=":j00_c0" function="crossing" crossingEdges="j00_j01 j01_j00">
        <lane id=":j00_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,4.00 -3.50,4.00" outlineShape="3.60,6.00 -3.60,6.00 -3.31,3.48 -2.90,2.00 -3.50,2.00 3.50,2.00 5.62,3.53 5.34,3.55 4.78,3.70 4.32,3.96 3.96,4.32 3.70,4.78 3.55,5.34"/>
    </edge>
    <edge id=":j00_w0" function="walkingarea">
        <lane id=":j00_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.16" width="4.00" shape="6.00,-3.50 6.00,-6.00 2.82,-5.76 0.12,-5.02 -2.08,-3.80 -3.80,-2.08 -5.02,0.12 -5.76,2.82 -6.00,6.00 -3.50,6.00 -3.31,3.48 -2.72,1.35 -1.76,-0.40 -0.40,-1.76 1.35,-2.72 3.48,-3.31"/>
    </edge>
    <edge id=":j00_w1" function="walkingarea">
        <lane id=":j00_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="3.50,6.00 6.00,6.00 6.00,3.50 5.34,3.55 4.78,3.70 4.32,3.96 3.96,4.32 3.70,4.78 3.55,5.34"/>
    </edge>
    <edge id=":j01_0" function="internal">
        <lane id=":j01_0_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="-1.75,104.50 -1.75,85.50"/>
    </edge>
    <edge id=":j01_1" function="internal">
        <lane id=":j01_1_0" index="0" disallow="pedestrian" speed="8.33" length="18.14" width="3.50" shape="-1.75,104.50 -1.05,99.58 1.06,96.06 4.58,93.95 9.50,93.25"/>
    </edge>
    <edge id=":j01_2" function="internal">
        <lane id=":j01_2_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="9.50,96.75 6.11,97.23 3.69,98.69 2.23,101.11 1.75,104.50"/>
    </edge>
    <edge id=":j01_3" function="internal">
        <lane id=":j01_3_0" index="0" disallow="pedestrian" speed="8.33" length="18.14" width="3.50" shape="9.50,96.75 4.58,96.05 1.06,93.94 -1.05,90.42 -1.75,85.50"/>
    </edge>
    <edge id=":j01_4" function="internal">
        <lane id=":j01_4_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="1.75,85.50 2.23,88.89 3.69,91.31 6.11,92.77 9.50,93.25"/>
    </edge>
    <edge id=":j01_5" function="internal">
        <lane id=":j01_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="1.75,85.50 1.75,104.50"/>
    </edge>
    <edge id=":j01_c0" function="crossing" crossingEdges="j01_j02 j02_j01">
        <lane id=":j01_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,102.50 -3.50,102.50" outlineShape="3.50,104.50 -3.50,104.50 -3.50,100.50 4.58,100.50 3.99,101.56 3.62,102.91"/>
    </edge>
    <edge id=":j01_c1" function="crossing" crossingEdges="j01_j11 j11_j01">
        <lane id=":j01_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="7.50,91.50 7.50,98.50" outlineShape="9.50,91.40 9.50,98.60 7.91,98.62 6.56,98.99 5.50,99.58 5.50,90.42 6.56,91.01 7.91,91.38"/>
    </edge>
    <edge id=":j01_c2" function="crossing" crossingEdges="j01_j00 j00_j01">
        <lane id=":j01_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,87.50 3.50,87.50" outlineShape="-3.60,85.50 3.50,85.50 3.62,87.09 3.99,88.44 4.58,89.50 -3.50,89.50"/>
    </edge>
    <edge id=":j01_w0" function="walkingarea">
        <lane id=":j01_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="-3.50,89.50 -3.50,85.50 -6.00,85.50 -6.00,104.50 -3.50,104.50 -3.50,100.50"/>
    </edge>
    <edge id=":j01_w1" function="walkingarea">
        <lane id=":j01_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="3.50,104.50 6.00,104.50 9.50,101.00 9.50,98.50 7.91,98.62 6.56,98.99 5.46,99.60 4.60,100.46 3.99,101.56 3.62,102.91"/>
    </edge>
    <edge id=":j01_w2" function="walkingarea">
        <lane id=":j01_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="9.50,91.50 9.50,89.00 6.00,85.50 3.50,85.50 3.62,87.09 3.99,88.44 4.60,89.54 5.46,90.40 6.56,91.01 7.91,91.38"/>
    </edge>
    <edge id=":j02_0" function="internal">
        <lane id=":j02_0_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="6.00,201.75 2.61,201.27 0.19,199.81 -1.27,197.39 -1.75,194.00"/>
    </edge>
    <edge id=":j02_1" function="internal">
        <lane id=":j02_1_0" index="0" disallow="pedestrian" speed="5.80" length="1.77" width="3.50" shape="1.75,194.00 2.00,195.75"/>
    </edge>
    <edge id=":j02_2" function="internal">
        <lane id=":j02_2_0" index="0" disallow="pedestrian" speed="5.80" length="5.09" width="3.50" shape="2.00,195.75 2.02,195.86 2.81,197.19 4.14,197.98 6.00,198.25"/>
    </edge>
    <edge id=":j02_c0" function="crossing" crossingEdges="j02_j12 j12_j02">
        <lane id=":j02_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="4.00,196.50 4.00,203.50" outlineShape="6.00,196.40 6.00,203.60 3.48,203.31 2.00,202.90 2.00,203.50 2.00,196.50 3.53,194.38 3.55,194.66 3.70,195.22 3.96,195.68 4.32,196.04 4.78,196.30 5.34,196.45"/>
    </edge>
    <edge id=":j02_w0" function="walkingarea">
        <lane id=":j02_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.16" width="4.00" shape="-3.50,194.00 -6.00,194.00 -5.76,197.18 -5.02,199.88 -3.80,202.08 -2.08,203.80 0.12,205.02 2.82,205.76 6.00,206.00 6.00,203.50 3.48,203.31 1.35,202.72 -0.40,201.76 -1.76,200.40 -2.72,198.65 -3.31,196.52"/>
    </edge>
    <edge id=":j02_w1" function="walkingarea">
        <lane id=":j02_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="6.00,196.50 6.00,194.00 3.50,194.00 3.55,194.66 3.70,195.22 3.96,195.68 4.32,196.04 4.78,196.30 5.34,196.45"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="68.25,9.50 67.77,6.11 66.31,3.69 64.50,2.60"/>
    </edge>
    <edge id=":j10_1" function="internal">
        <lane id=":j10_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" width="3.50" shape="68.25,9.50 68.95,4.58 71.06,1.06 74.58,-1.05 75.50,-1.18"/>
    </edge>
    <edge id=":j10_6" function="internal">
        <lane id=":j10_6_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="64.50,2.60 63.89,2.23 60.50,1.75"/>
    </edge>
    <edge id=":j10_7" function="internal">
        <lane id=":j10_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="75.50,-1.18 79.50,-1.75"/>
    </edge>
    <edge id=":j10_2" function="internal">
        <lane id=":j10_2_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="79.50,1.75 76.11,2.23 73.69,3.69 72.60,5.50"/>
    </edge>
    <edge id=":j10_3" function="internal">
        <lane id=":j10_3_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="79.50,1.75 60.50,1.75"/>
    </edge>
    <edge id=":j10_8" function="internal">
        <lane id=":j10_8_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="72.60,5.50 72.23,6.11 71.75,9.50"/>
    </edge>
    <edge id=":j10_4" function="internal">
        <lane id=":j10_4_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="60.50,-1.75 79.50,-1.75"/>
    </edge>
    <edge id=":j10_5" function="internal">
        <lane id=":j10_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="60.50,-1.75 65.42,-1.05 65.57,-0.96"/>
    </edge>
    <edge id=":j10_9" function="internal">
        <lane id=":j10_9_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="65.57,-0.96 68.94,1.06 71.05,4.58 71.75,9.50"/>
    </edge>
    <edge id=":j10_c0" function="crossing" crossingEdges="j10_j11 j11_j10">
        <lane id=":j10_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="73.50,7.50 66.50,7.50" outlineShape="73.60,9.50 66.40,9.50 66.38,7.91 66.01,6.56 65.42,5.50 74.58,5.50 73.99,6.56 73.62,7.91"/>
    </edge>
    <edge id=":j10_c1" function="crossing" crossingEdges="j10_j20 j20_j10">
        <lane id=":j10_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="77.50,-3.50 77.50,3.50" outlineShape="79.50,-3.50 79.50,3.60 79.50,3.50 77.91,3.62 76.56,3.99 75.50,4.58 75.50,-3.50"/>
    </edge>
    <edge id=":j10_c2" function="crossing" crossingEdges="j10_j00 j00_j10">
        <lane id=":j10_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="62.50,3.50 62.50,-3.50" outlineShape="60.50,3.50 60.50,-3.50 64.50,-3.50 64.50,4.58 63.44,3.99 62.09,3.62"/>
    </edge>
    <edge id=":j10_w0" function="walkingarea">
        <lane id=":j10_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="60.50,3.50 60.50,6.00 64.00,9.50 66.50,9.50 66.38,7.91 66.01,6.56 65.40,5.46 64.54,4.60 63.44,3.99 62.09,3.62"/>
    </edge>
    <edge id=":j10_w1" function="walkingarea">
        <lane id=":j10_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="73.50,9.50 76.00,9.50 79.50,6.00 79.50,3.50 77.91,3.62 76.56,3.99 75.46,4.60 74.60,5.46 73.99,6.56 73.62,7.91"/>
    </edge>
    <edge id=":j10_w2" function="walkingarea">
        <lane id=":j10_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="75.50,-3.50 79.50,-3.50 79.50,-6.00 60.50,-6.00 60.50,-3.50 64.50,-3.50"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="68.25,104.50 67.77,101.11 66.31,98.69 64.50,97.60"/>
    </edge>
    <edge id=":j11_1" function="internal">
        <lane id=":j11_1_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="68.25,104.50 68.25,85.50"/>
    </edge>
    <edge id=":j11_2" function="internal">
        <lane id=":j11_2_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="68.25,104.50 68.95,99.58 69.04,99.43"/>
    </edge>
    <edge id=":j11_12" function="internal">
        <lane id=":j11_12_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="64.50,97.60 63.89,97.23 60.50,96.75"/>
    </edge>
    <edge id=":j11_13" function="internal">
        <lane id=":j11_13_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="69.04,99.43 71.06,96.06 74.58,93.95 79.50,93.25"/>
    </edge>
    <edge id=":j11_3" function="internal">
        <lane id=":j11_3_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="79.50,96.75 76.11,97.23 73.69,98.69 72.60,100.50"/>
    </edge>
    <edge id=":j11_4" function="internal">
        <lane id=":j11_4_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="79.50,96.75 60.50,96.75"/>
    </edge>
    <edge id=":j11_5" function="internal">
        <lane id=":j11_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="79.50,96.75 74.58,96.05 74.43,95.96"/>
    </edge>
    <edge id=":j11_14" function="internal">
        <lane id=":j11_14_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="72.60,100.50 72.23,101.11 71.75,104.50"/>
    </edge>
    <edge id=":j11_15" function="internal">
        <lane id=":j11_15_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="74.43,95.96 71.06,93.94 68.95,90.42 68.25,85.50"/>
    </edge>
    <edge id=":j11_6" function="internal">
        <lane id=":j11_6_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="71.75,85.50 72.23,88.89 73.69,91.31 75.50,92.40"/>
    </edge>
    <edge id=":j11_7" function="internal">
        <lane id=":j11_7_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="71.75,85.50 71.75,104.50"/>
    </edge>
    <edge id=":j11_8" function="internal">
        <lane id=":j11_8_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="71.75,85.50 71.05,90.42 70.96,90.57"/>
    </edge>
    <edge id=":j11_16" function="internal">
        <lane id=":j11_16_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="75.50,92.40 76.11,92.77 79.50,93.25"/>
    </edge>
    <edge id=":j11_17" function="internal">
        <lane id=":j11_17_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="70.96,90.57 68.94,93.94 65.42,96.05 60.50,96.75"/>
    </edge>
    <edge id=":j11_9" function="internal">
        <lane id=":j11_9_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="60.50,93.25 63.89,92.77 66.31,91.31 67.40,89.50"/>
    </edge>
    <edge id=":j11_10" function="internal">
        <lane id=":j11_10_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="60.50,93.25 79.50,93.25"/>
    </edge>
    <edge id=":j11_11" function="internal">
        <lane id=":j11_11_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="60.50,93.25 65.42,93.95 65.57,94.04"/>
    </edge>
    <edge id=":j11_18" function="internal">
        <lane id=":j11_18_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="67.40,89.50 67.77,88.89 68.25,85.50"/>
    </edge>
    <edge id=":j11_19" function="internal">
        <lane id=":j11_19_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="65.57,94.04 68.94,96.06 71.05,99.58 71.75,104.50"/>
    </edge>
    <edge id=":j11_c0" function="crossing" crossingEdges="j11_j12 j12_j11">
        <lane id=":j11_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="73.50,102.50 66.50,102.50" outlineShape="73.60,104.50 66.40,104.50 66.38,102.91 66.01,101.56 65.42,100.50 74.58,100.50 73.99,101.56 73.62,102.91"/>
    </edge>
    <edge id=":j11_c1" function="crossing" crossingEdges="j11_j21 j21_j11">
        <lane id=":j11_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="77.50,91.50 77.50,98.50" outlineShape="79.50,91.40 79.50,98.60 77.91,98.62 76.56,98.99 75.50,99.58 75.50,90.42 76.56,91.01 77.91,91.38"/>
    </edge>
    <edge id=":j11_c2" function="crossing" crossingEdges="j11_j10 j10_j11">
        <lane id=":j11_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="66.50,87.50 73.50,87.50" outlineShape="66.40,85.50 73.60,85.50 73.62,87.09 73.99,88.44 74.58,89.50 65.42,89.50 66.01,88.44 66.38,87.09"/>
    </edge>
    <edge id=":j11_c3" function="crossing" crossingEdges="j11_j01 j01_j11">
        <lane id=":j11_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="62.50,98.50 62.50,91.50" outlineShape="60.50,98.60 60.50,91.40 62.09,91.38 63.44,91.01 64.50,90.42 64.50,99.58 63.44,98.99 62.09,98.62"/>
    </edge>
    <edge id=":j11_w0" function="walkingarea">
        <lane id=":j11_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="60.50,98.50 60.50,101.00 64.00,104.50 66.50,104.50 66.38,102.91 66.01,101.56 65.40,100.46 64.54,99.60 63.44,98.99 62.09,98.62"/>
    </edge>
    <edge id=":j11_w1" function="walkingarea">
        <lane id=":j11_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="73.50,104.50 76.00,104.50 79.50,101.00 79.50,98.50 77.91,98.62 76.56,98.99 75.46,99.60 74.60,100.46 73.99,101.56 73.62,102.91"/>
    </edge>
    <edge id=":j11_w2" function="walkingarea">
        <lane id=":j11_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="79.50,91.50 79.50,89.00 76.00,85.50 73.50,85.50 73.62,87.09 73.99,88.44 74.60,89.54 75.46,90.40 76.56,91.01 77.91,91.38"/>
    </edge>
    <edge id=":j11_w3" function="walkingarea">
        <lane id=":j11_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="66.50,85.50 64.00,85.50 60.50,89.00 60.50,91.50 62.09,91.38 63.44,91.01 64.54,90.40 65.40,89.54 66.01,88.44 66.38,87.09"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="79.50,201.75 60.50,201.75"/>
    </edge>
    <edge id=":j12_1" function="internal">
        <lane id=":j12_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="79.50,201.75 74.58,201.05 74.43,200.96"/>
    </edge>
    <edge id=":j12_6" function="internal">
        <lane id=":j12_6_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="74.43,200.96 71.06,198.94 68.95,195.42 68.25,190.50"/>
    </edge>
    <edge id=":j12_2" function="internal">
        <lane id=":j12_2_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="71.75,190.50 72.23,193.89 73.69,196.31 75.50,197.40"/>
    </edge>
    <edge id=":j12_3" function="internal">
        <lane id=":j12_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" width="3.50" shape="71.75,190.50 71.05,195.42 68.94,198.94 65.42,201.05 64.50,201.18"/>
    </edge>
    <edge id=":j12_7" function="internal">
        <lane id=":j12_7_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="75.50,197.40 76.11,197.77 79.50,198.25"/>
    </edge>
    <edge id=":j12_8" function="internal">
        <lane id=":j12_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="64.50,201.18 60.50,201.75"/>
    </edge>
    <edge id=":j12_4" function="internal">
        <lane id=":j12_4_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="60.50,198.25 63.89,197.77 66.31,196.31 67.40,194.50"/>
    </edge>
    <edge id=":j12_5" function="internal">
        <lane id=":j12_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="60.50,198.25 79.50,198.25"/>
    </edge>
    <edge id=":j12_9" function="internal">
        <lane id=":j12_9_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="67.40,194.50 67.77,193.89 68.25,190.50"/>
    </edge>
    <edge id=":j12_c0" function="crossing" crossingEdges="j12_j22 j22_j12">
        <lane id=":j12_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="77.50,196.50 77.50,203.50" outlineShape="79.50,196.40 79.50,203.60 75.50,203.50 75.50,195.42 76.56,196.01 77.91,196.38"/>
    </edge>
    <edge id=":j12_c1" function="crossing" crossingEdges="j12_j11 j11_j12">
        <lane id=":j12_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="66.50,192.50 73.50,192.50" outlineShape="66.40,190.50 73.60,190.50 73.62,192.09 73.99,193.44 74.58,194.50 65.42,194.50 66.01,193.44 66.38,192.09"/>
    </edge>
    <edge id=":j12_c2" function="crossing" crossingEdges="j12_j02 j02_j12">
        <lane id=":j12_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="62.50,203.50 62.50,196.50" outlineShape="60.50,203.60 60.50,196.40 62.09,196.38 63.44,196.01 64.50,195.42 64.50,203.50"/>
    </edge>
    <edge id=":j12_w0" function="walkingarea">
        <lane id=":j12_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="64.50,203.50 60.50,203.50 60.50,206.00 79.50,206.00 79.50,203.50 75.50,203.50"/>
    </edge>
    <edge id=":j12_w1" function="walkingarea">
        <lane id=":j12_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="79.50,196.50 79.50,194.00 76.00,190.50 73.50,190.50 73.62,192.09 73.99,193.44 74.60,194.54 75.46,195.40 76.56,196.01 77.91,196.38"/>
    </edge>
    <edge id=":j12_w2" function="walkingarea">
        <lane id=":j12_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="66.50,190.50 64.00,190.50 60.50,194.00 60.50,196.50 62.09,196.38 63.44,196.01 64.54,195.40 65.40,194.54 66.01,193.44 66.38,192.09"/>
    </edge>
    <edge id=":j20_0" function="internal">
        <lane id=":j20_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="133.25,9.50 132.77,6.11 131.31,3.69 129.50,2.60"/>
    </edge>
    <edge id=":j20_1" function="internal">
        <lane id=":j20_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" width="3.50" shape="133.25,9.50 133.95,4.58 136.06,1.06 139.58,-1.05 140.50,-1.18"/>
    </edge>
    <edge id=":j20_6" function="internal">
        <lane id=":j20_6_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="129.50,2.60 128.89,2.23 125.50,1.75"/>
    </edge>
    <edge id=":j20_7" function="internal">
        <lane id=":j20_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="140.50,-1.18 144.50,-1.75"/>
    </edge>
    <edge id=":j20_2" function="internal">
        <lane id=":j20_2_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="144.50,1.75 141.11,2.23 138.69,3.69 137.60,5.50"/>
    </edge>
    <edge id=":j20_3" function="internal">
        <lane id=":j20_3_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="144.50,1.75 125.50,1.75"/>
    </edge>
    <edge id=":j20_8" function="internal">
        <lane id=":j20_8_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="137.60,5.50 137.23,6.11 136.75,9.50"/>
    </edge>
    <edge id=":j20_4" function="internal">
        <lane id=":j20_4_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="125.50,-1.75 144.50,-1.75"/>
    </edge>
    <edge id=":j20_5" function="internal">
        <lane id=":j20_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="125.50,-1.75 130.42,-1.05 130.57,-0.96"/>
    </edge>
    <edge id=":j20_9" function="internal">
        <lane id=":j20_9_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="130.57,-0.96 133.94,1.06 136.05,4.58 136.75,9.50"/>
    </edge>
    <edge id=":j20_c0" function="crossing" crossingEdges="j20_j21 j21_j20">
        <lane id=":j20_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="138.50,7.50 131.50,7.50" outlineShape="138.60,9.50 131.40,9.50 131.38,7.91 131.01,6.56 130.42,5.50 139.58,5.50 138.99,6.56 138.62,7.91"/>
    </edge>
    <edge id=":j20_c1" function="crossing" crossingEdges="j20_j30 j30_j20">
        <lane id=":j20_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="142.50,-3.50 142.50,3.50" outlineShape="144.50,-3.50 144.50,3.60 144.50,3.50 142.91,3.62 141.56,3.99 140.50,4.58 140.50,-3.50"/>
    </edge>
    <edge id=":j20_c2" function="crossing" crossingEdges="j20_j10 j10_j20">
        <lane id=":j20_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="127.50,3.50 127.50,-3.50" outlineShape="125.50,3.50 125.50,-3.50 129.50,-3.50 129.50,4.58 128.44,3.99 127.09,3.62"/>
    </edge>
    <edge id=":j20_w0" function="walkingarea">
        <lane id=":j20_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="125.50,3.50 125.50,6.00 129.00,9.50 131.50,9.50 131.38,7.91 131.01,6.56 130.40,5.46 129.54,4.60 128.44,3.99 127.09,3.62"/>
    </edge>
    <edge id=":j20_w1" function="walkingarea">
        <lane id=":j20_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="138.50,9.50 141.00,9.50 144.50,6.00 144.50,3.50 142.91,3.62 141.56,3.99 140.46,4.60 139.60,5.46 138.99,6.56 138.62,7.91"/>
    </edge>
    <edge id=":j20_w2" function="walkingarea">
        <lane id=":j20_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="140.50,-3.50 144.50,-3.50 144.50,-6.00 125.50,-6.00 125.50,-3.50 129.50,-3.50"/>
    </edge>
    <edge id=":j21_0" function="internal">
        <lane id=":j21_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="133.25,104.50 132.77,101.11 131.31,98.69 129.50,97.60"/>
    </edge>
    <edge id=":j21_1" function="internal">
        <lane id=":j21_1_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="133.25,104.50 133.25,85.50"/>
    </edge>
    <edge id=":j21_2" function="internal">
        <lane id=":j21_2_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="133.25,104.50 133.95,99.58 134.04,99.43"/>
    </edge>
    <edge id=":j21_12" function="internal">
        <lane id=":j21_12_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="129.50,97.60 128.89,97.23 125.50,96.75"/>
    </edge>
    <edge id=":j21_13" function="internal">
        <lane id=":j21_13_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="134.04,99.43 136.06,96.06 139.58,93.95 144.50,93.25"/>
    </edge>
    <edge id=":j21_3" function="internal">
        <lane id=":j21_3_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="144.50,96.75 141.11,97.23 138.69,98.69 137.60,100.50"/>
    </edge>
    <edge id=":j21_4" function="internal">
        <lane id=":j21_4_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="144.50,96.75 125.50,96.75"/>
    </edge>
    <edge id=":j21_5" function="internal">
        <lane id=":j21_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="144.50,96.75 139.58,96.05 139.43,95.96"/>
    </edge>
    <edge id=":j21_14" function="internal">
        <lane id=":j21_14_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="137.60,100.50 137.23,101.11 136.75,104.50"/>
    </edge>
    <edge id=":j21_15" function="internal">
        <lane id=":j21_15_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="139.43,95.96 136.06,93.94 133.95,90.42 133.25,85.50"/>
    </edge>
    <edge id=":j21_6" function="internal">
        <lane id=":j21_6_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="136.75,85.50 137.23,88.89 138.69,91.31 140.50,92.40"/>
    </edge>
    <edge id=":j21_7" function="internal">
        <lane id=":j21_7_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="136.75,85.50 136.75,104.50"/>
    </edge>
    <edge id=":j21_8" function="internal">
        <lane id=":j21_8_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="136.75,85.50 136.05,90.42 135.96,90.57"/>
    </edge>
    <edge id=":j21_16" function="internal">
        <lane id=":j21_16_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="140.50,92.40 141.11,92.77 144.50,93.25"/>
    </edge>
    <edge id=":j21_17" function="internal">
        <lane id=":j21_17_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="135.96,90.57 133.94,93.94 130.42,96.05 125.50,96.75"/>
    </edge>
    <edge id=":j21_9" function="internal">
        <lane id=":j21_9_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="125.50,93.25 128.89,92.77 131.31,91.31 132.40,89.50"/>
    </edge>
    <edge id=":j21_10" function="internal">
        <lane id=":j21_10_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="125.50,93.25 144.50,93.25"/>
    </edge>
    <edge id=":j21_11" function="internal">
        <lane id=":j21_11_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="125.50,93.25 130.42,93.95 130.57,94.04"/>
    </edge>
    <edge id=":j21_18" function="internal">
        <lane id=":j21_18_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="132.40,89.50 132.77,88.89 133.25,85.50"/>
    </edge>
    <edge id=":j21_19" function="internal">
        <lane id=":j21_19_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="130.57,94.04 133.94,96.06 136.05,99.58 136.75,104.50"/>
    </edge>
    <edge id=":j21_c0" function="crossing" crossingEdges="j21_j22 j22_j21">
        <lane id=":j21_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="138.50,102.50 131.50,102.50" outlineShape="138.60,104.50 131.40,104.50 131.38,102.91 131.01,101.56 130.42,100.50 139.58,100.50 138.99,101.56 138.62,102.91"/>
    </edge>
    <edge id=":j21_c1" function="crossing" crossingEdges="j21_j31 j31_j21">
        <lane id=":j21_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="142.50,91.50 142.50,98.50" outlineShape="144.50,91.40 144.50,98.60 142.91,98.62 141.56,98.99 140.50,99.58 140.50,90.42 141.56,91.01 142.91,91.38"/>
    </edge>
    <edge id=":j21_c2" function="crossing" crossingEdges="j21_j20 j20_j21">
        <lane id=":j21_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="131.50,87.50 138.50,87.50" outlineShape="131.40,85.50 138.60,85.50 138.62,87.09 138.99,88.44 139.58,89.50 130.42,89.50 131.01,88.44 131.38,87.09"/>
    </edge>
    <edge id=":j21_c3" function="crossing" crossingEdges="j21_j11 j11_j21">
        <lane id=":j21_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="127.50,98.50 127.50,91.50" outlineShape="125.50,98.60 125.50,91.40 127.09,91.38 128.44,91.01 129.50,90.42 129.50,99.58 128.44,98.99 127.09,98.62"/>
    </edge>
    <edge id=":j21_w0" function="walkingarea">
        <lane id=":j21_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="125.50,98.50 125.50,101.00 129.00,104.50 131.50,104.50 131.38,102.91 131.01,101.56 130.40,100.46 129.54,99.60 128.44,98.99 127.09,98.62"/>
    </edge>
    <edge id=":j21_w1" function="walkingarea">
        <lane id=":j21_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="138.50,104.50 141.00,104.50 144.50,101.00 144.50,98.50 142.91,98.62 141.56,98.99 140.46,99.60 139.60,100.46 138.99,101.56 138.62,102.91"/>
    </edge>
    <edge id=":j21_w2" function="walkingarea">
        <lane id=":j21_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="144.50,91.50 144.50,89.00 141.00,85.50 138.50,85.50 138.62,87.09 138.99,88.44 139.60,89.54 140.46,90.40 141.56,91.01 142.91,91.38"/>
    </edge>
    <edge id=":j21_w3" function="walkingarea">
        <lane id=":j21_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="131.50,85.50 129.00,85.50 125.50,89.00 125.50,91.50 127.09,91.38 128.44,91.01 129.54,90.40 130.40,89.54 131.01,88.44 131.38,87.09"/>
    </edge>
    <edge id=":j22_0" function="internal">
        <lane id=":j22_0_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="144.50,201.75 125.50,201.75"/>
    </edge>
    <edge id=":j22_1" function="internal">
        <lane id=":j22_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="144.50,201.75 139.58,201.05 139.43,200.96"/>
    </edge>
    <edge id=":j22_6" function="internal">
        <lane id=":j22_6_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="139.43,200.96 136.06,198.94 133.95,195.42 133.25,190.50"/>
    </edge>
    <edge id=":j22_2" function="internal">
        <lane id=":j22_2_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="136.75,190.50 137.23,193.89 138.69,196.31 141.11,197.77 144.50,198.25"/>
    </edge>
    <edge id=":j22_3" function="internal">
        <lane id=":j22_3_0" index="0" disallow="pedestrian" speed="8.33" length="18.14" width="3.50" shape="136.75,190.50 136.05,195.42 133.94,198.94 130.42,201.05 125.50,201.75"/>
    </edge>
    <edge id=":j22_4" function="internal">
        <lane id=":j22_4_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="125.50,198.25 128.89,197.77 131.31,196.31 132.40,194.50"/>
    </edge>
    <edge id=":j22_5" function="internal">
        <lane id=":j22_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="125.50,198.25 144.50,198.25"/>
    </edge>
    <edge id=":j22_7" function="internal">
        <lane id=":j22_7_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="132.40,194.50 132.77,193.89 133.25,190.50"/>
    </edge>
    <edge id=":j22_c0" function="crossing" crossingEdges="j22_j32 j32_j22">
        <lane id=":j22_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="142.50,196.50 142.50,203.50" outlineShape="144.50,196.40 144.50,203.60 140.50,203.50 140.50,195.42 141.56,196.01 142.91,196.38"/>
    </edge>
    <edge id=":j22_c1" function="crossing" crossingEdges="j22_j21 j21_j22">
        <lane id=":j22_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="131.50,192.50 138.50,192.50" outlineShape="131.40,190.50 138.60,190.50 138.62,192.09 138.99,193.44 139.58,194.50 130.42,194.50 131.01,193.44 131.38,192.09"/>
    </edge>
    <edge id=":j22_c2" function="crossing" crossingEdges="j22_j12 j12_j22">
        <lane id=":j22_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="127.50,203.50 127.50,196.50" outlineShape="125.50,203.60 125.50,196.40 127.09,196.38 128.44,196.01 129.50,195.42 129.50,203.50"/>
    </edge>
    <edge id=":j22_w0" function="walkingarea">
        <lane id=":j22_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="129.50,203.50 125.50,203.50 125.50,206.00 144.50,206.00 144.50,203.50 140.50,203.50"/>
    </edge>
    <edge id=":j22_w1" function="walkingarea">
        <lane id=":j22_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="144.50,196.50 144.50,194.00 141.00,190.50 138.50,190.50 138.62,192.09 138.99,193.44 139.60,194.54 140.46,195.40 141.56,196.01 142.91,196.38"/>
    </edge>
    <edge id=":j22_w2" function="walkingarea">
        <lane id=":j22_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="131.50,190.50 129.00,190.50 125.50,194.00 125.50,196.50 127.09,196.38 128.44,196.01 129.54,195.40 130.40,194.54 131.01,193.44 131.38,192.09"/>
    </edge>
    <edge id=":j30_0" function="internal">
        <lane id=":j30_0_0" index="0" disallow="pedestrian" speed="5.80" length="6.85" width="3.50" shape="198.25,6.00 197.98,4.14 197.19,2.81 195.86,2.02 194.00,1.75"/>
    </edge>
    <edge id=":j30_1" function="internal">
        <lane id=":j30_1_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="194.00,-1.75 197.39,-1.27 199.81,0.19 201.27,2.61 201.75,6.00"/>
    </edge>
    <edge id=":j30_c0" function="crossing" crossingEdges="j30_j31 j31_j30">
        <lane id=":j30_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,4.00 196.50,4.00" outlineShape="203.60,6.00 196.40,6.00 196.45,5.34 196.30,4.78 196.04,4.32 195.68,3.96 195.22,3.70 194.66,3.55 194.38,3.53 196.50,2.00 203.50,2.00 202.90,2.00 203.31,3.48"/>
    </edge>
    <edge id=":j30_w0" function="walkingarea">
        <lane id=":j30_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="194.00,3.50 194.00,6.00 196.50,6.00 196.45,5.34 196.30,4.78 196.04,4.32 195.68,3.96 195.22,3.70 194.66,3.55"/>
    </edge>
    <edge id=":j30_w1" function="walkingarea">
        <lane id=":j30_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.16" width="4.00" shape="203.50,6.00 206.00,6.00 205.76,2.82 205.02,0.12 203.80,-2.08 202.08,-3.80 199.88,-5.02 197.18,-5.76 194.00,-6.00 194.00,-3.50 196.52,-3.31 198.65,-2.72 200.40,-1.76 201.76,-0.40 202.72,1.35 203.31,3.48"/>
    </edge>
    <edge id=":j31_0" function="internal">
        <lane id=":j31_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="198.25,104.50 197.77,101.11 196.31,98.69 194.50,97.60"/>
    </edge>
    <edge id=":j31_1" function="internal">
        <lane id=":j31_1_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="198.25,104.50 198.25,85.50"/>
    </edge>
    <edge id=":j31_6" function="internal">
        <lane id=":j31_6_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="194.50,97.60 193.89,97.23 190.50,96.75"/>
    </edge>
    <edge id=":j31_2" function="internal">
        <lane id=":j31_2_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="201.75,85.50 201.75,104.50"/>
    </edge>
    <edge id=":j31_3" function="internal">
        <lane id=":j31_3_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="201.75,85.50 201.05,90.42 200.96,90.57"/>
    </edge>
    <edge id=":j31_7" function="internal">
        <lane id=":j31_7_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="200.96,90.57 198.94,93.94 195.42,96.05 190.50,96.75"/>
    </edge>
    <edge id=":j31_4" function="internal">
        <lane id=":j31_4_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="190.50,93.25 193.89,92.77 196.31,91.31 197.40,89.50"/>
    </edge>
    <edge id=":j31_5" function="internal">
        <lane id=":j31_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" width="3.50" shape="190.50,93.25 195.42,93.95 198.94,96.06 201.05,99.58 201.18,100.50"/>
    </edge>
    <edge id=":j31_8" function="internal">
        <lane id=":j31_8_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="197.40,89.50 197.77,88.89 198.25,85.50"/>
    </edge>
    <edge id=":j31_9" function="internal">
        <lane id=":j31_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="201.18,100.50 201.75,104.50"/>
    </edge>
    <edge id=":j31_c0" function="crossing" crossingEdges="j31_j32 j32_j31">
        <lane id=":j31_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,102.50 196.50,102.50" outlineShape="203.60,104.50 196.40,104.50 196.38,102.91 196.01,101.56 195.42,100.50 203.50,100.50"/>
    </edge>
    <edge id=":j31_c1" function="crossing" crossingEdges="j31_j30 j30_j31">
        <lane id=":j31_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,87.50 203.50,87.50" outlineShape="196.40,85.50 203.60,85.50 203.50,89.50 195.42,89.50 196.01,88.44 196.38,87.09"/>
    </edge>
    <edge id=":j31_c2" function="crossing" crossingEdges="j31_j21 j21_j31">
        <lane id=":j31_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="192.50,98.50 192.50,91.50" outlineShape="190.50,98.60 190.50,91.40 192.09,91.38 193.44,91.01 194.50,90.42 194.50,99.58 193.44,98.99 192.09,98.62"/>
    </edge>
    <edge id=":j31_w0" function="walkingarea">
        <lane id=":j31_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="190.50,98.50 190.50,101.00 194.00,104.50 196.50,104.50 196.38,102.91 196.01,101.56 195.40,100.46 194.54,99.60 193.44,98.99 192.09,98.62"/>
    </edge>
    <edge id=":j31_w1" function="walkingarea">
        <lane id=":j31_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="203.50,100.50 203.50,104.50 206.00,104.50 206.00,85.50 203.50,85.50 203.50,89.50"/>
    </edge>
    <edge id=":j31_w2" function="walkingarea">
        <lane id=":j31_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="196.50,85.50 194.00,85.50 190.50,89.00 190.50,91.50 192.09,91.38 193.44,91.01 194.54,90.40 195.40,89.54 196.01,88.44 196.38,87.09"/>
    </edge>
    <edge id=":j32_0" function="internal">
        <lane id=":j32_0_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="201.75,194.00 201.27,197.39 199.81,199.81 197.39,201.27 194.00,201.75"/>
    </edge>
    <edge id=":j32_1" function="internal">
        <lane id=":j32_1_0" index="0" disallow="pedestrian" speed="5.80" length="1.77" width="3.50" shape="194.00,198.25 195.75,198.00"/>
    </edge>
    <edge id=":j32_2" function="internal">
        <lane id=":j32_2_0" index="0" disallow="pedestrian" speed="5.80" length="5.09" width="3.50" shape="195.75,198.00 195.86,197.98 197.19,197.19 197.98,195.86 198.25,194.00"/>
    </edge>
    <edge id=":j32_c0" function="crossing" crossingEdges="j32_j31 j31_j32">
        <lane id=":j32_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,196.00 203.50,196.00" outlineShape="196.40,194.00 203.60,194.00 203.31,196.52 202.90,198.00 203.50,198.00 196.50,198.00 194.38,196.47 194.66,196.45 195.22,196.30 195.68,196.04 196.04,195.68 196.30,195.22 196.45,194.66"/>
    </edge>
    <edge id=":j32_w0" function="walkingarea">
        <lane id=":j32_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.16" width="4.00" shape="194.00,203.50 194.00,206.00 197.18,205.76 199.88,205.02 202.08,203.80 203.80,202.08 205.02,199.88 205.76,197.18 206.00,194.00 203.50,194.00 203.31,196.52 202.72,198.65 201.76,200.40 200.40,201.76 198.65,202.72 196.52,203.31"/>
    </edge>
    <edge id=":j32_w1" function="walkingarea">
        <lane id=":j32_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="196.50,194.00 194.00,194.00 194.00,196.50 194.66,196.45 195.22,196.30 195.68,196.04 196.04,195.68 196.30,195.22 196.45,194.66"/>
    </edge>

    <edge id="j00_j01" from="j00" to="j01" priority="2" type="street">
        <lane id="j00_j01_0" index="0" allow="pedestrian" speed="8.33" length="79.50" width="2.50" shape="4.75,6.00 4.75,85.50"/>
        <lane id="j00_j01_1" index="1" disallow="pedestrian" speed="8.33" length="79.50" width="3.50" shape="1.75,6.00 1.75,85.50"/>
    </edge>
    <edge id="j00_j10" from="j00" to="j10" priority="2" type="street">
        <lane id="j00_j10_0" index="0" allow="pedestrian" speed="8.33" length="54.50" width="2.50" shape="6.00,-4.75 60.50,-4.75"/>
        <lane id="j00_j10_1" index="1" disallow="pedestrian" speed="8.33" length="54.50" width="3.50" shape="6.00,-1.75 60.50,-1.75"/>
    </edge>
    <edge id="j01_j00" from="j01" to="j00" priority="2" type="street">
        <lane id="j01_j00_0" index="0" allow="pedestrian" speed="8.33" length="79.50" width="2.50" shape="-4.75,85.50 -4.75,6.00"/>
        <lane id="j01_j00_1" index="1" disallow="pedestrian" speed="8.33" length="79.50" width="3.50" shape="-1.75,85.50 -1.75,6.00"/>
    </edge>
    <edge id="j01_j02" from="j01" to="j02" priority="2" type="street">
        <lane id="j01_j02_0" index="0" allow="pedestrian" speed="8.33" length="89.50" width="2.50" shape="4.75,104.50 4.75,194.00"/>
        <lane id="j01_j02_1" index="1" disallow="pedestrian" speed="8.33" length="89.50" width="3.50" shape="1.75,104.50 1.75,194.00"/>
    </edge>
    <edge id="j01_j11" from="j01" to="j11" priority="2" type="street">
        <lane id="j01_j11_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.50" shape="9.50,90.25 60.50,90.25"/>
        <lane id="j01_j11_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="9.50,93.25 60.50,93.25"/>
    </edge>
    <edge id="j02_j01" from="j02" to="j01" priority="2" type="street">
        <lane id="j02_j01_0" index="0" allow="pedestrian" speed="8.33" length="89.50" width="2.50" shape="-4.75,194.00 -4.75,104.50"/>
        <lane id="j02_j01_1" index="1" disallow="pedestrian" speed="8.33" length="89.50" width="3.50" shape="-1.75,194.00 -1.75,104.50"/>
    </edge>
    <edge id="j02_j12" from="j02" to="j12" priority="2" type="street">
        <lane id="j02_j12_0" index="0" allow="pedestrian" speed="8.33" length="54.50" width="2.50" shape="6.00,195.25 60.50,195.25"/>
        <lane id="j02_j12_1" index="1" disallow="pedestrian" speed="8.33" length="54.50" width="3.50" shape="6.00,198.25 60.50,198.25"/>
    </edge>
    <edge id="j10_j00" from="j10" to="j00" priority="2" type="street">
        <lane id="j10_j00_0" index="0" allow="pedestrian" speed="8.33" length="54.50" width="2.50" shape="60.50,4.75 6.00,4.75"/>
        <lane id="j10_j00_1" index="1" disallow="pedestrian" speed="8.33" length="54.50" width="3.50" shape="60.50,1.75 6.00,1.75"/>
    </edge>
    <edge id="j10_j11" from="j10" to="j11" priority="2" type="street">
        <lane id="j10_j11_0" index="0" allow="pedestrian" speed="8.33" length="76.00" width="2.50" shape="74.75,9.50 74.75,85.50"/>
        <lane id="j10_j11_1" index="1" disallow="pedestrian" speed="8.33" length="76.00" width="3.50" shape="71.75,9.50 71.75,85.50"/>
    </edge>
    <edge id="j10_j20" from="j10" to="j20" priority="2" type="street">
        <lane id="j10_j20_0" index="0" allow="pedestrian" speed="8.33" length="46.00" width="2.50" shape="79.50,-4.75 125.50,-4.75"/>
        <lane id="j10_j20_1" index="1" disallow="pedestrian" speed="8.33" length="46.00" width="3.50" shape="79.50,-1.75 125.50,-1.75"/>
    </edge>
    <edge id="j11_j01" from="j11" to="j01" priority="2" type="street">
        <lane id="j11_j01_0" index="0" allow="pedestrian" speed="8.33" length="51.00" width="2.50" shape="60.50,99.75 9.50,99.75"/>
        <lane id="j11_j01_1" index="1" disallow="pedestrian" speed="8.33" length="51.00" width="3.50" shape="60.50,96.75 9.50,96.75"/>
    </edge>
    <edge id="j11_j10" from="j11" to="j10" priority="2" type="street">
        <lane id="j11_j10_0" index="0" allow="pedestrian" speed="8.33" length="76.00" width="2.50" shape="65.25,85.50 65.25,9.50"/>
        <lane id="j11_j10_1" index="1" disallow="pedestrian" speed="8.33" length="76.00" width="3.50" shape="68.25,85.50 68.25,9.50"/>
    </edge>
    <edge id="j11_j12" from="j11" to="j12" priority="2" type="street">
        <lane id="j11_j12_0" index="0" allow="pedestrian" speed="8.33" length="86.00" width="2.50" shape="74.75,104.50 74.75,190.50"/>
        <lane id="j11_j12_1" index="1" disallow="pedestrian" speed="8.33" length="86.00" width="3.50" shape="71.75,104.50 71.75,190.50"/>
    </edge>
    <edge id="j11_j21" from="j11" to="j21" priority="2" type="street">
        <lane id="j11_j21_0" index="0" allow="pedestrian" speed="8.33" length="46.00" width="2.50" shape="79.50,90.25 125.50,90.25"/>
        <lane id="j11_j21_1" index="1" disallow="pedestrian" speed="8.33" length="46.00" width="3.50" shape="79.50,93.25 125.50,93.25"/>
    </edge>
    <edge id="j12_j02" from="j12" to="j02" priority="2" type="street">
        <lane id="j12_j02_0" index="0" allow="pedestrian" speed="8.33" length="54.50" width="2.50" shape="60.50,204.75 6.00,204.75"/>
        <lane id="j12_j02_1" index="1" disallow="pedestrian" speed="8.33" length="54.50" width="3.50" shape="60.50,201.75 6.00,201.75"/>
    </edge>
    <edge id="j12_j11" from="j12" to="j11" priority="2" type="street">
        <lane id="j12_j11_0" index="0" allow="pedestrian" speed="8.33" length="86.00" width="2.50" shape="65.25,190.50 65.25,104.50"/>
        <lane id="j12_j11_1" index="1" disallow="pedestrian" speed="8.33" length="86.00" width="3.50" shape="68.25,190.50 68.25,104.50"/>
    </edge>
    <edge id="j12_j22" from="j12" to="j22" priority="2" type="street">
        <lane id="j12_j22_0" index="0" allow="pedestrian" speed="8.33" length="46.00" width="2.50" shape="79.50,195.25 125.50,195.25"/>
        <lane id="j12_j22_1" index="1" disallow="pedestrian" speed="8.33" length="46.00" width="3.50" shape="79.50,198.25 125.50,198.25"/>
    </edge>
    <edge id="j20_j10" from="j20" to="j10" priority="2" type="street">
        <lane id="j20_j10_0" index="0" allow="pedestrian" speed="8.33" length="46.00" width="2.50" shape="125.50,4.75 79.50,4.75"/>
        <lane id="j20_j10_1" index="1" disallow="pedestrian" speed="8.33" length="46.00" width="3.50" shape="125.50,1.75 79.50,1.75"/>
    </edge>
    <edge id="j20_j21" from="j20" to="j21" priority="2" type="street">
        <lane id="j20_j21_0" index="0" allow="pedestrian" speed="8.33" length="76.00" width="2.50" shape="139.75,9.50 139.75,85.50"/>
        <lane id="j20_j21_1" index="1" disallow="pedestrian" speed="8.33" length="76.00" width="3.50" shape="136.75,9.50 136.75,85.50"/>
    </edge>
    <edge id="j20_j30" from="j20" to="j30" priority="2" type="street">
        <lane id="j20_j30_0" index="0" allow="pedestrian" speed="8.33" length="49.50" width="2.50" shape="144.50,-4.75 194.00,-4.75"/>
        <lane id="j20_j30_1" index="1" disallow="pedestrian" speed="8.33" length="49.50" width="3.50" shape="144.50,-1.75 194.00,-1.75"/>
    </edge>
    <edge id="j21_j11" from="j21" to="j11" priority="2" type="street">
        <lane id="j21_j11_0" index="0" allow="pedestrian" speed="8.33" length="46.00" width="2.50" shape="125.50,99.75 79.50,99.75"/>
        <lane id="j21_j11_1" index="1" disallow="pedestrian" speed="8.33" length="46.00" width="3.50" shape="125.50,96.75 79.50,96.75"/>
    </edge>
    <edge id="j21_j20" from="j21" to="j20" priority="2" type="street">
        <lane id="j21_j20_0" index="0" allow="pedestrian" speed="8.33" length="76.00" width="2.50" shape="130.25,85.50 130.25,9.50"/>
        <lane id="j21_j20_1" index="1" disallow="pedestrian" speed="8.33" length="76.00" width="3.50" shape="133.25,85.50 133.25,9.50"/>
    </edge>
    <edge id="j21_j22" from="j21" to="j22" priority="2" type="street">
        <lane id="j21_j22_0" index="0" allow="pedestrian" speed="8.33" length="86.00" width="2.50" shape="139.75,104.50 139.75,190.50"/>
        <lane id="j21_j22_1" index="1" disallow="pedestrian" speed="8.33" length="86.00" width="3.50" shape="136.75,104.50 136.75,190.50"/>
    </edge>
    <edge id="j21_j31" from="j21" to="j31" priority="2" type="street">
        <lane id="j21_j31_0" index="0" allow="pedestrian" speed="8.33" length="46.00" width="2.50" shape="144.50,90.25 190.50,90.25"/>
        <lane id="j21_j31_1" index="1" disallow="pedestrian" speed="8.33" length="46.00" width="3.50" shape="144.50,93.25 190.50,93.25"/>
    </edge>
    <edge id="j22_j12" from="j22" to="j12" priority="2" type="street">
        <lane id="j22_j12_0" index="0" allow="pedestrian" speed="8.33" length="46.00" width="2.50" shape="125.50,204.75 79.50,204.75"/>
        <lane id="j22_j12_1" index="1" disallow="pedestrian" speed="8.33" length="46.00" width="3.50" shape="125.50,201.75 79.50,201.75"/>
    </edge>
    <edge id="j22_j21" from="j22" to="j21" priority="2" type="street">
        <lane id="j22_j21_0" index="0" allow="pedestrian" speed="8.33" length="86.00" width="2.50" shape="130.25,190.50 130.25,104.50"/>
        <lane id="j22_j21_1" index="1" disallow="pedestrian" speed="8.33" length="86.00" width="3.50" shape="133.25,190.50 133.25,104.50"/>
    </edge>
    <edge id="j22_j32" from="j22" to="j32" priority="2" type="street">
        <lane id="j22_j32_0" index="0" allow="pedestrian" speed="8.33" length="49.50" width="2.50" shape="144.50,195.25 194.00,195.25"/>
        <lane id="j22_j32_1" index="1" disallow="pedestrian" speed="8.33" length="49.50" width="3.50" shape="144.50,198.25 194.00,198.25"/>
    </edge>
    <edge id="j30_j20" from="j30" to="j20" priority="2" type="street">
        <lane id="j30_j20_0" index="0" allow="pedestrian" speed="8.33" length="49.50" width="2.50" shape="194.00,4.75 144.50,4.75"/>
        <lane id="j30_j20_1" index="1" disallow="pedestrian" speed="8.33" length="49.50" width="3.50" shape="194.00,1.75 144.50,1.75"/>
    </edge>
    <edge id="j30_j31" from="j30" to="j31" priority="2" type="street">
        <lane id="j30_j31_0" index="0" allow="pedestrian" speed="8.33" length="79.50" width="2.50" shape="204.75,6.00 204.75,85.50"/>
        <lane id="j30_j31_1" index="1" disallow="pedestrian" speed="8.33" length="79.50" width="3.50" shape="201.75,6.00 201.75,85.50"/>
    </edge>
    <edge id="j31_j21" from="j31" to="j21" priority="2" type="street">
        <lane id="j31_j21_0" index="0" allow="pedestrian" speed="8.33" length="46.00" width="2.50" shape="190.50,99.75 144.50,99.75"/>
        <lane id="j31_j21_1" index="1" disallow="pedestrian" speed="8.33" length="46.00" width="3.50" shape="190.50,96.75 144.50,96.75"/>
    </edge>
    <edge id="j31_j30" from="j31" to="j30" priority="2" type="street">
        <lane id="j31_j30_0" index="0" allow="pedestrian" speed="8.33" length="79.50" width="2.50" shape="195.25,85.50 195.25,6.00"/>
        <lane id="j31_j30_1" index="1" disallow="pedestrian" speed="8.33" length="79.50" width="3.50" shape="198.25,85.50 198.25,6.00"/>
    </edge>
    <edge id="j31_j32" from="j31" to="j32" priority="2" type="street">
        <lane id="j31_j32_0" index="0" allow="pedestrian" speed="8.33" length="89.50" width="2.50" shape="204.75,104.50 204.75,194.00"/>
        <lane id="j31_j32_1" index="1" disallow="pedestrian" speed="8.33" length="89.50" width="3.50" shape="201.75,104.50 201.75,194.00"/>
    </edge>
    <edge id="j32_j22" from="j32" to="j22" priority="2" type="street">
        <lane id="j32_j22_0" index="0" allow="pedestrian" speed="8.33" length="49.50" width="2.50" shape="194.00,204.75 144.50,204.75"/>
        <lane id="j32_j22_1" index="1" disallow="pedestrian" speed="8.33" length="49.50" width="3.50" shape="194.00,201.75 144.50,201.75"/>
    </edge>
    <edge id="j32_j31" from="j32" to="j31" priority="2" type="street">
        <lane id="j32_j31_0" index="0" allow="pedestrian" speed="8.33" length="89.50" width="2.50" shape="195.25,194.00 195.25,104.50"/>
        <lane id="j32_j31_1" index="1" disallow="pedestrian" speed="8.33" length="89.50" width="3.50" shape="198.25,194.00 198.25,104.50"/>
    </edge>

    <tlLogic id="j10" type="static" programID="0" offset="0">
        <phase duration="22" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="22" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j11" type="static" programID="0" offset="0">
        <phase duration="22" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="22" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="j12" type="static" programID="0" offset="0">
        <phase duration="22" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="22" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="j20" type="static" programID="0" offset="0">
        <phase duration="22" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="22" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j21" type="static" programID="0" offset="0">
        <phase duration="22" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="22" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="j31" type="static" programID="0" offset="0">
        <phase duration="22" state="gGGgrrrrG"/>
        <phase duration="5"  state="gGGgrrrrr"/>
        <phase duration="3"  state="yyyyrrrrr"/>
        <phase duration="22" state="rrrrggGGr"/>
        <phase duration="5"  state="rrrrggrrr"/>
        <phase duration="3"  state="rrrryyrrr"/>
    </tlLogic>

    <junction id="j00" type="priority" x="0.00" y="0.00" incLanes="j01_j00_0 j01_j00_1 j10_j00_0 j10_j00_1 :j00_w1_0" intLanes=":j00_0_0 :j00_2_0 :j00_c0_0" shape="-6.00,6.00 6.00,6.00 6.00,-6.00 2.82,-5.76 0.12,-5.02 -2.08,-3.80 -3.80,-2.08 -5.02,0.12 -5.76,2.82" radius="3.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="j01" type="allway_stop" x="0.00" y="95.00" incLanes="j02_j01_0 j02_j01_1 j11_j01_0 j11_j01_1 j00_j01_0 j00_j01_1 :j01_w1_0 :j01_w2_0 :j01_w0_0" intLanes=":j01_0_0 :j01_1_0 :j01_2_0 :j01_3_0 :j01_4_0 :j01_5_0 :j01_c0_0 :j01_c1_0 :j01_c2_0" shape="-6.00,104.50 6.00,104.50 6.29,102.79 6.64,102.14 7.14,101.64 7.79,101.29 8.57,101.07 9.50,101.00 9.50,89.00 7.79,88.71 7.14,88.36 6.64,87.86 6.29,87.21 6.07,86.43 6.00,85.50 -6.00,85.50" radius="3.50">
        <request index="0" response="000001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="000001110" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="j02" type="priority" x="0.00" y="200.00" incLanes="j12_j02_0 j12_j02_1 j01_j02_0 j01_j02_1 :j02_w1_0" intLanes=":j02_0_0 :j02_2_0 :j02_c0_0" shape="6.00,206.00 6.00,194.00 -6.00,194.00 -5.76,197.18 -5.02,199.88 -3.80,202.08 -2.08,203.80 0.12,205.02 2.82,205.76" radius="3.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="j10" type="traffic_light" x="70.00" y="0.00" incLanes="j11_j10_0 j11_j10_1 j20_j10_0 j20_j10_1 j00_j10_0 j00_j10_1 :j10_w1_0 :j10_w2_0 :j10_w0_0" intLanes=":j10_6_0 :j10_7_0 :j10_8_0 :j10_3_0 :j10_4_0 :j10_9_0 :j10_c0_0 :j10_c1_0 :j10_c2_0" shape="64.00,9.50 76.00,9.50 76.29,7.79 76.64,7.14 77.14,6.64 77.79,6.29 78.57,6.07 79.50,6.00 79.50,-6.00 60.50,-6.00 60.50,6.00 62.21,6.29 62.86,6.64 63.36,7.14 63.71,7.79 63.93,8.57" radius="3.50">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="j11" type="traffic_light" x="70.00" y="95.00" incLanes="j12_j11_0 j12_j11_1 j21_j11_0 j21_j11_1 j10_j11_0 j10_j11_1 j01_j11_0 j01_j11_1 :j11_w1_0 :j11_w2_0 :j11_w3_0 :j11_w0_0" intLanes=":j11_12_0 :j11_1_0 :j11_13_0 :j11_14_0 :j11_4_0 :j11_15_0 :j11_16_0 :j11_7_0 :j11_17_0 :j11_18_0 :j11_10_0 :j11_19_0 :j11_c0_0 :j11_c1_0 :j11_c2_0 :j11_c3_0" shape="64.00,104.50 76.00,104.50 76.29,102.79 76.64,102.14 77.14,101.64 77.79,101.29 78.57,101.07 79.50,101.00 79.50,89.00 77.79,88.71 77.14,88.36 76.64,87.86 76.29,87.21 76.07,86.43 76.00,85.50 64.00,85.50 63.71,87.21 63.36,87.86 62.86,88.36 62.21,88.71 61.43,88.93 60.50,89.00 60.50,101.00 62.21,101.29 62.86,101.64 63.36,102.14 63.71,102.79 63.93,103.57" radius="3.50">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="j12" type="traffic_light" x="70.00" y="200.00" incLanes="j22_j12_0 j22_j12_1 j11_j12_0 j11_j12_1 j02_j12_0 j02_j12_1 :j12_w1_0 :j12_w2_0 :j12_w0_0" intLanes=":j12_0_0 :j12_6_0 :j12_7_0 :j12_8_0 :j12_9_0 :j12_5_0 :j12_c0_0 :j12_c1_0 :j12_c2_0" shape="79.50,206.00 79.50,194.00 77.79,193.71 77.14,193.36 76.64,192.86 76.29,192.21 76.07,191.43 76.00,190.50 64.00,190.50 63.71,192.21 63.36,192.86 62.86,193.36 62.21,193.71 61.43,193.93 60.50,194.00 60.50,206.00" radius="3.50">
        <request index="0" response="101001000" foes="101001000" cont="0"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011100000" foes="011100000" cont="1"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000000" foes="110000010" cont="1"/>
        <request index="5" response="101001100" foes="101001110" cont="0"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="j20" type="traffic_light" x="135.00" y="0.00" incLanes="j21_j20_0 j21_j20_1 j30_j20_0 j30_j20_1 j10_j20_0 j10_j20_1 :j20_w1_0 :j20_w2_0 :j20_w0_0" intLanes=":j20_6_0 :j20_7_0 :j20_8_0 :j20_3_0 :j20_4_0 :j20_9_0 :j20_c0_0 :j20_c1_0 :j20_c2_0" shape="129.00,9.50 141.00,9.50 141.29,7.79 141.64,7.14 142.14,6.64 142.79,6.29 143.57,6.07 144.50,6.00 144.50,-6.00 125.50,-6.00 125.50,6.00 127.21,6.29 127.86,6.64 128.36,7.14 128.71,7.79 128.93,8.57" radius="3.50">
        <request index="0" response="101001000" foes="101001000" cont="1"/>
        <request index="1" response="011111000" foes="011111000" cont="1"/>
        <request index="2" response="011000000" foes="011100000" cont="1"/>
        <request index="3" response="110000011" foes="110100011" cont="0"/>
        <request index="4" response="110000010" foes="110000010" cont="0"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="j21" type="traffic_light" x="135.00" y="95.00" incLanes="j22_j21_0 j22_j21_1 j31_j21_0 j31_j21_1 j20_j21_0 j20_j21_1 j11_j21_0 j11_j21_1 :j21_w1_0 :j21_w2_0 :j21_w3_0 :j21_w0_0" intLanes=":j21_12_0 :j21_1_0 :j21_13_0 :j21_14_0 :j21_4_0 :j21_15_0 :j21_16_0 :j21_7_0 :j21_17_0 :j21_18_0 :j21_10_0 :j21_19_0 :j21_c0_0 :j21_c1_0 :j21_c2_0 :j21_c3_0" shape="129.00,104.50 141.00,104.50 141.29,102.79 141.64,102.14 142.14,101.64 142.79,101.29 143.57,101.07 144.50,101.00 144.50,89.00 142.79,88.71 142.14,88.36 141.64,87.86 141.29,87.21 141.07,86.43 141.00,85.50 129.00,85.50 128.71,87.21 128.36,87.86 127.86,88.36 127.21,88.71 126.43,88.93 125.50,89.00 125.50,101.00 127.21,101.29 127.86,101.64 128.36,102.14 128.71,102.79 128.93,103.57" radius="3.50">
        <request index="0"  response="1001000000000000" foes="1001000100010000" cont="1"/>
        <request index="1"  response="0101101000100000" foes="0101111100110000" cont="0"/>
        <request index="2"  response="0011100011100000" foes="0011110011110000" cont="1"/>
        <request index="3"  response="0011000010000000" foes="0011100010000000" cont="1"/>
        <request index="4"  response="1010000110000111" foes="1010100110000111" cont="0"/>
        <request index="5"  response="0110011110000110" foes="0110011110000110" cont="1"/>
        <request index="6"  response="0110000000000000" foes="0110010000000100" cont="1"/>
        <request index="7"  response="0101100000101000" foes="0101110000111100" cont="0"/>
        <request index="8"  response="1100100000100011" foes="1100110000110011" cont="1"/>
        <request index="9"  response="1100000000000010" foes="1100000000100010" cont="1"/>
        <request index="10" response="1010000111000110" foes="1010000111100110" cont="0"/>
        <request index="11" response="1001000110011110" foes="1001000110011110" cont="1"/>
        <request index="12" response="0000000000000000" foes="0000100010001111" cont="0"/>
        <request index="13" response="0000000000000000" foes="0000010001111100" cont="0"/>
        <request index="14" response="0000000000000000" foes="0000001111100010" cont="0"/>
        <request index="15" response="0000000000000000" foes="0000111100010001" cont="0"/>
    </junction>
    <junction id="j22" type="priority" x="135.00" y="200.00" incLanes="j32_j22_0 j32_j22_1 j21_j22_0 j21_j22_1 j12_j22_0 j12_j22_1 :j22_w1_0 :j22_w2_0 :j22_w0_0" intLanes=":j22_0_0 :j22_6_0 :j22_2_0 :j22_3_0 :j22_7_0 :j22_5_0 :j22_c0_0 :j22_c1_0 :j22_c2_0" shape="144.50,206.00 144.50,194.00 142.79,193.71 142.14,193.36 141.64,192.86 141.29,192.21 141.07,191.43 141.00,190.50 129.00,190.50 128.71,192.21 128.36,192.86 127.86,193.36 127.21,193.71 126.43,193.93 125.50,194.00 125.50,206.00" radius="3.50">
        <request index="0" response="000000000" foes="101001000" cont="0"/>
        <request index="1" response="010110000" foes="011111000" cont="1"/>
        <request index="2" response="001100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000000" foes="110000010" cont="1"/>
        <request index="5" response="000000000" foes="101001110" cont="0"/>
        <request index="6" response="000100011" foes="000100111" cont="0"/>
        <request index="7" response="000001100" foes="000011110" cont="0"/>
        <request index="8" response="000110001" foes="000111001" cont="0"/>
    </junction>
    <junction id="j30" type="priority" x="200.00" y="0.00" incLanes="j31_j30_0 j31_j30_1 j20_j30_0 j20_j30_1 :j30_w1_0" intLanes=":j30_0_0 :j30_1_0 :j30_c0_0" shape="194.00,6.00 206.00,6.00 205.76,2.82 205.02,0.12 203.80,-2.08 202.08,-3.80 199.88,-5.02 197.18,-5.76 194.00,-6.00" radius="3.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="j31" type="traffic_light" x="200.00" y="95.00" incLanes="j32_j31_0 j32_j31_1 j30_j31_0 j30_j31_1 j21_j31_0 j21_j31_1 :j31_w1_0 :j31_w2_0 :j31_w0_0" intLanes=":j31_6_0 :j31_1_0 :j31_2_0 :j31_7_0 :j31_8_0 :j31_9_0 :j31_c0_0 :j31_c1_0 :j31_c2_0" shape="194.00,104.50 206.00,104.50 206.00,85.50 194.00,85.50 193.71,87.21 193.36,87.86 192.86,88.36 192.21,88.71 191.43,88.93 190.50,89.00 190.50,101.00 192.21,101.29 192.86,101.64 193.36,102.14 193.71,102.79 193.93,103.57" radius="3.50">
        <request index="0" response="101000000" foes="101001000" cont="1"/>
        <request index="1" response="011110000" foes="011111000" cont="0"/>
        <request index="2" response="011100000" foes="011100000" cont="0"/>
        <request index="3" response="110100011" foes="110100011" cont="1"/>
        <request index="4" response="110000010" foes="110000010" cont="1"/>
        <request index="5" response="101001110" foes="101001110" cont="1"/>
        <request index="6" response="000000000" foes="000100111" cont="0"/>
        <request index="7" response="000000000" foes="000011110" cont="0"/>
        <request index="8" response="000000000" foes="000111001" cont="0"/>
    </junction>
    <junction id="j32" type="priority" x="200.00" y="200.00" incLanes="j31_j32_0 j31_j32_1 j22_j32_0 j22_j32_1 :j32_w1_0" intLanes=":j32_0_0 :j32_2_0 :j32_c0_0" shape="206.00,194.00 194.00,194.00 194.00,206.00 197.18,205.76 199.88,205.02 202.08,203.80 203.80,202.08 205.02,199.88 205.76,197.18" radius="3.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":j00_2_0" type="internal" x="4.25" y="2.00" incLanes=":j00_1_0" intLanes=":j00_c0_0"/>
    <junction id=":j02_2_0" type="internal" x="2.00" y="195.75" incLanes=":j02_1_0" intLanes=":j02_c0_0"/>
    <junction id=":j10_6_0" type="internal" x="64.50" y="2.60" incLanes=":j10_0_0" intLanes=":j10_3_0 :j10_c0_0 :j10_c2_0"/>
    <junction id=":j10_7_0" type="internal" x="75.50" y="-1.18" incLanes=":j10_1_0" intLanes=":j10_3_0 :j10_4_0 :j10_5_0 :j10_c0_0 :j10_c1_0"/>
    <junction id=":j10_8_0" type="internal" x="72.60" y="5.50" incLanes=":j10_2_0" intLanes=":j10_5_0 :j10_c0_0 :j10_c1_0"/>
    <junction id=":j10_9_0" type="internal" x="65.57" y="-0.96" incLanes=":j10_5_0 j20_j10_1" intLanes=":j10_1_0 :j10_2_0 :j10_3_0 :j10_c0_0 :j10_c2_0"/>
    <junction id=":j11_12_0" type="internal" x="64.50" y="97.60" incLanes=":j11_0_0" intLanes=":j11_4_0 :j11_8_0 :j11_c0_0 :j11_c3_0"/>
    <junction id=":j11_13_0" type="internal" x="69.04" y="99.43" incLanes=":j11_2_0 j10_j11_1" intLanes=":j11_4_0 :j11_5_0 :j11_6_0 :j11_7_0 :j11_10_0 :j11_11_0 :j11_c0_0 :j11_c1_0"/>
    <junction id=":j11_14_0" type="internal" x="72.60" y="100.50" incLanes=":j11_3_0" intLanes=":j11_7_0 :j11_11_0 :j11_c0_0 :j11_c1_0"/>
    <junction id=":j11_15_0" type="internal" x="74.43" y="95.96" incLanes=":j11_5_0 j01_j11_1" intLanes=":j11_1_0 :j11_2_0 :j11_7_0 :j11_8_0 :j11_9_0 :j11_10_0 :j11_c1_0 :j11_c2_0"/>
    <junction id=":j11_16_0" type="internal" x="75.50" y="92.40" incLanes=":j11_6_0" intLanes=":j11_2_0 :j11_10_0 :j11_c1_0 :j11_c2_0"/>
    <junction id=":j11_17_0" type="internal" x="70.96" y="90.57" incLanes=":j11_8_0 j12_j11_1" intLanes=":j11_0_0 :j11_1_0 :j11_4_0 :j11_5_0 :j11_10_0 :j11_11_0 :j11_c2_0 :j11_c3_0"/>
    <junction id=":j11_18_0" type="internal" x="67.40" y="89.50" incLanes=":j11_9_0" intLanes=":j11_1_0 :j11_5_0 :j11_c2_0 :j11_c3_0"/>
    <junction id=":j11_19_0" type="internal" x="65.57" y="94.04" incLanes=":j11_11_0 j21_j11_1" intLanes=":j11_1_0 :j11_2_0 :j11_3_0 :j11_4_0 :j11_7_0 :j11_8_0 :j11_c0_0 :j11_c3_0"/>
    <junction id=":j12_6_0" type="internal" x="74.43" y="200.96" incLanes=":j12_1_0 j02_j12_1" intLanes=":j12_3_0 :j12_4_0 :j12_5_0 :j12_c0_0 :j12_c1_0"/>
    <junction id=":j12_7_0" type="internal" x="75.50" y="197.40" incLanes=":j12_2_0" intLanes=":j12_5_0 :j12_c0_0 :j12_c1_0"/>
    <junction id=":j12_8_0" type="internal" x="64.50" y="201.18" incLanes=":j12_3_0" intLanes=":j12_0_0 :j12_1_0 :j12_5_0 :j12_c1_0 :j12_c2_0"/>
    <junction id=":j12_9_0" type="internal" x="67.40" y="194.50" incLanes=":j12_4_0" intLanes=":j12_1_0 :j12_c1_0 :j12_c2_0"/>
    <junction id=":j20_6_0" type="internal" x="129.50" y="2.60" incLanes=":j20_0_0" intLanes=":j20_3_0 :j20_c0_0 :j20_c2_0"/>
    <junction id=":j20_7_0" type="internal" x="140.50" y="-1.18" incLanes=":j20_1_0" intLanes=":j20_3_0 :j20_4_0 :j20_5_0 :j20_c0_0 :j20_c1_0"/>
    <junction id=":j20_8_0" type="internal" x="137.60" y="5.50" incLanes=":j20_2_0" intLanes=":j20_5_0 :j20_c0_0 :j20_c1_0"/>
    <junction id=":j20_9_0" type="internal" x="130.57" y="-0.96" incLanes=":j20_5_0 j30_j20_1" intLanes=":j20_1_0 :j20_2_0 :j20_3_0 :j20_c0_0 :j20_c2_0"/>
    <junction id=":j21_12_0" type="internal" x="129.50" y="97.60" incLanes=":j21_0_0" intLanes=":j21_4_0 :j21_8_0 :j21_c0_0 :j21_c3_0"/>
    <junction id=":j21_13_0" type="internal" x="134.04" y="99.43" incLanes=":j21_2_0 j20_j21_1" intLanes=":j21_4_0 :j21_5_0 :j21_6_0 :j21_7_0 :j21_10_0 :j21_11_0 :j21_c0_0 :j21_c1_0"/>
    <junction id=":j21_14_0" type="internal" x="137.60" y="100.50" incLanes=":j21_3_0" intLanes=":j21_7_0 :j21_11_0 :j21_c0_0 :j21_c1_0"/>
    <junction id=":j21_15_0" type="internal" x="139.43" y="95.96" incLanes=":j21_5_0 j11_j21_1" intLanes=":j21_1_0 :j21_2_0 :j21_7_0 :j21_8_0 :j21_9_0 :j21_10_0 :j21_c1_0 :j21_c2_0"/>
    <junction id=":j21_16_0" type="internal" x="140.50" y="92.40" incLanes=":j21_6_0" intLanes=":j21_2_0 :j21_10_0 :j21_c1_0 :j21_c2_0"/>
    <junction id=":j21_17_0" type="internal" x="135.96" y="90.57" incLanes=":j21_8_0 j22_j21_1" intLanes=":j21_0_0 :j21_1_0 :j21_4_0 :j21_5_0 :j21_10_0 :j21_11_0 :j21_c2_0 :j21_c3_0"/>
    <junction id=":j21_18_0" type="internal" x="132.40" y="89.50" incLanes=":j21_9_0" intLanes=":j21_1_0 :j21_5_0 :j21_c2_0 :j21_c3_0"/>
    <junction id=":j21_19_0" type="internal" x="130.57" y="94.04" incLanes=":j21_11_0 j31_j21_1" intLanes=":j21_1_0 :j21_2_0 :j21_3_0 :j21_4_0 :j21_7_0 :j21_8_0 :j21_c0_0 :j21_c3_0"/>
    <junction id=":j22_6_0" type="internal" x="139.43" y="200.96" incLanes=":j22_1_0 j12_j22_1" intLanes=":j22_3_0 :j22_4_0 :j22_5_0 :j22_c0_0 :j22_c1_0"/>
    <junction id=":j22_7_0" type="internal" x="132.40" y="194.50" incLanes=":j22_4_0" intLanes=":j22_1_0 :j22_c1_0 :j22_c2_0"/>
    <junction id=":j31_6_0" type="internal" x="194.50" y="97.60" incLanes=":j31_0_0" intLanes=":j31_3_0 :j31_c0_0 :j31_c2_0"/>
    <junction id=":j31_7_0" type="internal" x="200.96" y="90.57" incLanes=":j31_3_0 j32_j31_1" intLanes=":j31_0_0 :j31_1_0 :j31_5_0 :j31_c1_0 :j31_c2_0"/>
    <junction id=":j31_8_0" type="internal" x="197.40" y="89.50" incLanes=":j31_4_0" intLanes=":j31_1_0 :j31_c1_0 :j31_c2_0"/>
    <junction id=":j31_9_0" type="internal" x="201.18" y="100.50" incLanes=":j31_5_0" intLanes=":j31_1_0 :j31_2_0 :j31_3_0 :j31_c0_0 :j31_c2_0"/>
    <junction id=":j32_2_0" type="internal" x="195.75" y="198.00" incLanes=":j32_1_0" intLanes=":j32_c0_0"/>

    <connection from="j00_j01" to="j01_j11" fromLane="1" toLane="1" via=":j01_4_0" dir="r" state="w"/>
    <connection from="j00_j01" to="j01_j02" fromLane="1" toLane="1" via=":j01_5_0" dir="s" state="w"/>
    <connection from="j00_j10" to="j10_j20" fromLane="1" toLane="1" via=":j10_4_0" tl="j10" linkIndex="4" dir="s" state="o"/>
    <connection from="j00_j10" to="j10_j11" fromLane="1" toLane="1" via=":j10_5_0" tl="j10" linkIndex="5" dir="l" state="o"/>
    <connection from="j01_j00" to="j00_j10" fromLane="1" toLane="1" via=":j00_0_0" dir="l" state="M"/>
    <connection from="j01_j02" to="j02_j12" fromLane="1" toLane="1" via=":j02_1_0" dir="r" state="m"/>
    <connection from="j01_j11" to="j11_j10" fromLane="1" toLane="1" via=":j11_9_0" tl="j11" linkIndex="9" dir="r" state="o"/>
    <connection from="j01_j11" to="j11_j21" fromLane="1" toLane="1" via=":j11_10_0" tl="j11" linkIndex="10" dir="s" state="o"/>
    <connection from="j01_j11" to="j11_j12" fromLane="1" toLane="1" via=":j11_11_0" tl="j11" linkIndex="11" dir="l" state="o"/>
    <connection from="j02_j01" to="j01_j00" fromLane="1" toLane="1" via=":j01_0_0" dir="s" state="w"/>
    <connection from="j02_j01" to="j01_j11" fromLane="1" toLane="1" via=":j01_1_0" dir="l" state="w"/>
    <connection from="j02_j12" to="j12_j11" fromLane="1" toLane="1" via=":j12_4_0" tl="j12" linkIndex="4" dir="r" state="o"/>
    <connection from="j02_j12" to="j12_j22" fromLane="1" toLane="1" via=":j12_5_0" tl="j12" linkIndex="5" dir="s" state="o"/>
    <connection from="j10_j00" to="j00_j01" fromLane="1" toLane="1" via=":j00_1_0" dir="r" state="m"/>
    <connection from="j10_j11" to="j11_j21" fromLane="1" toLane="1" via=":j11_6_0" tl="j11" linkIndex="6" dir="r" state="o"/>
    <connection from="j10_j11" to="j11_j12" fromLane="1" toLane="1" via=":j11_7_0" tl="j11" linkIndex="7" dir="s" state="o"/>
    <connection from="j10_j11" to="j11_j01" fromLane="1" toLane="1" via=":j11_8_0" tl="j11" linkIndex="8" dir="l" state="o"/>
    <connection from="j10_j20" to="j20_j30" fromLane="1" toLane="1" via=":j20_4_0" tl="j20" linkIndex="4" dir="s" state="o"/>
    <connection from="j10_j20" to="j20_j21" fromLane="1" toLane="1" via=":j20_5_0" tl="j20" linkIndex="5" dir="l" state="o"/>
    <connection from="j11_j01" to="j01_j02" fromLane="1" toLane="1" via=":j01_2_0" dir="r" state="w"/>
    <connection from="j11_j01" to="j01_j00" fromLane="1" toLane="1" via=":j01_3_0" dir="l" state="w"/>
    <connection from="j11_j10" to="j10_j00" fromLane="1" toLane="1" via=":j10_0_0" tl="j10" linkIndex="0" dir="r" state="o"/>
    <connection from="j11_j10" to="j10_j20" fromLane="1" toLane="1" via=":j10_1_0" tl="j10" linkIndex="1" dir="l" state="o"/>
    <connection from="j11_j12" to="j12_j22" fromLane="1" toLane="1" via=":j12_2_0" tl="j12" linkIndex="2" dir="r" state="o"/>
    <connection from="j11_j12" to="j12_j02" fromLane="1" toLane="1" via=":j12_3_0" tl="j12" linkIndex="3" dir="l" state="o"/>
    <connection from="j11_j21" to="j21_j20" fromLane="1" toLane="1" via=":j21_9_0" tl="j21" linkIndex="9" dir="r" state="o"/>
    <connection from="j11_j21" to="j21_j31" fromLane="1" toLane="1" via=":j21_10_0" tl="j21" linkIndex="10" dir="s" state="o"/>
    <connection from="j11_j21" to="j21_j22" fromLane="1" toLane="1" via=":j21_11_0" tl="j21" linkIndex="11" dir="l" state="o"/>
    <connection from="j12_j02" to="j02_j01" fromLane="1" toLane="1" via=":j02_0_0" dir="l" state="M"/>
    <connection from="j12_j11" to="j11_j01" fromLane="1" toLane="1" via=":j11_0_0" tl="j11" linkIndex="0" dir="r" state="o"/>
    <connection from="j12_j11" to="j11_j10" fromLane="1" toLane="1" via=":j11_1_0" tl="j11" linkIndex="1" dir="s" state="o"/>
    <connection from="j12_j11" to="j11_j21" fromLane="1" toLane="1" via=":j11_2_0" tl="j11" linkIndex="2" dir="l" state="o"/>
    <connection from="j12_j22" to="j22_j21" fromLane="1" toLane="1" via=":j22_4_0" dir="r" state="m"/>
    <connection from="j12_j22" to="j22_j32" fromLane="1" toLane="1" via=":j22_5_0" dir="s" state="M"/>
    <connection from="j20_j10" to="j10_j11" fromLane="1" toLane="1" via=":j10_2_0" tl="j10" linkIndex="2" dir="r" state="o"/>
    <connection from="j20_j10" to="j10_j00" fromLane="1" toLane="1" via=":j10_3_0" tl="j10" linkIndex="3" dir="s" state="o"/>
    <connection from="j20_j21" to="j21_j31" fromLane="1" toLane="1" via=":j21_6_0" tl="j21" linkIndex="6" dir="r" state="o"/>
    <connection from="j20_j21" to="j21_j22" fromLane="1" toLane="1" via=":j21_7_0" tl="j21" linkIndex="7" dir="s" state="o"/>
    <connection from="j20_j21" to="j21_j11" fromLane="1" toLane="1" via=":j21_8_0" tl="j21" linkIndex="8" dir="l" state="o"/>
    <connection from="j20_j30" to="j30_j31" fromLane="1" toLane="1" via=":j30_1_0" dir="l" state="m"/>
    <connection from="j21_j11" to="j11_j12" fromLane="1" toLane="1" via=":j11_3_0" tl="j11" linkIndex="3" dir="r" state="o"/>
    <connection from="j21_j11" to="j11_j01" fromLane="1" toLane="1" via=":j11_4_0" tl="j11" linkIndex="4" dir="s" state="o"/>
    <connection from="j21_j11" to="j11_j10" fromLane="1" toLane="1" via=":j11_5_0" tl="j11" linkIndex="5" dir="l" state="o"/>
    <connection from="j21_j20" to="j20_j10" fromLane="1" toLane="1" via=":j20_0_0" tl="j20" linkIndex="0" dir="r" state="o"/>
    <connection from="j21_j20" to="j20_j30" fromLane="1" toLane="1" via=":j20_1_0" tl="j20" linkIndex="1" dir="l" state="o"/>
    <connection from="j21_j22" to="j22_j32" fromLane="1" toLane="1" via=":j22_2_0" dir="r" state="m"/>
    <connection from="j21_j22" to="j22_j12" fromLane="1" toLane="1" via=":j22_3_0" dir="l" state="m"/>
    <connection from="j21_j31" to="j31_j30" fromLane="1" toLane="1" via=":j31_4_0" tl="j31" linkIndex="4" dir="r" state="o"/>
    <connection from="j21_j31" to="j31_j32" fromLane="1" toLane="1" via=":j31_5_0" tl="j31" linkIndex="5" dir="l" state="o"/>
    <connection from="j22_j12" to="j12_j02" fromLane="1" toLane="1" via=":j12_0_0" tl="j12" linkIndex="0" dir="s" state="o"/>
    <connection from="j22_j12" to="j12_j11" fromLane="1" toLane="1" via=":j12_1_0" tl="j12" linkIndex="1" dir="l" state="o"/>
    <connection from="j22_j21" to="j21_j11" fromLane="1" toLane="1" via=":j21_0_0" tl="j21" linkIndex="0" dir="r" state="o"/>
    <connection from="j22_j21" to="j21_j20" fromLane="1" toLane="1" via=":j21_1_0" tl="j21" linkIndex="1" dir="s" state="o"/>
    <connection from="j22_j21" to="j21_j31" fromLane="1" toLane="1" via=":j21_2_0" tl="j21" linkIndex="2" dir="l" state="o"/>
    <connection from="j22_j32" to="j32_j31" fromLane="1" toLane="1" via=":j32_1_0" dir="r" state="m"/>
    <connection from="j30_j20" to="j20_j21" fromLane="1" toLane="1" via=":j20_2_0" tl="j20" linkIndex="2" dir="r" state="o"/>
    <connection from="j30_j20" to="j20_j10" fromLane="1" toLane="1" via=":j20_3_0" tl="j20" linkIndex="3" dir="s" state="o"/>
    <connection from="j30_j31" to="j31_j32" fromLane="1" toLane="1" via=":j31_2_0" tl="j31" linkIndex="2" dir="s" state="o"/>
    <connection from="j30_j31" to="j31_j21" fromLane="1" toLane="1" via=":j31_3_0" tl="j31" linkIndex="3" dir="l" state="o"/>
    <connection from="j31_j21" to="j21_j22" fromLane="1" toLane="1" via=":j21_3_0" tl="j21" linkIndex="3" dir="r" state="o"/>
    <connection from="j31_j21" to="j21_j11" fromLane="1" toLane="1" via=":j21_4_0" tl="j21" linkIndex="4" dir="s" state="o"/>
    <connection from="j31_j21" to="j21_j20" fromLane="1" toLane="1" via=":j21_5_0" tl="j21" linkIndex="5" dir="l" state="o"/>
    <connection from="j31_j30" to="j30_j20" fromLane="1" toLane="1" via=":j30_0_0" dir="r" state="M"/>
    <connection from="j31_j32" to="j32_j22" fromLane="1" toLane="1" via=":j32_0_0" dir="l" state="M"/>
    <connection from="j32_j22" to="j22_j12" fromLane="1" toLane="1" via=":j22_0_0" dir="s" state="M"/>
    <connection from="j32_j22" to="j22_j21" fromLane="1" toLane="1" via=":j22_1_0" dir="l" state="m"/>
    <connection from="j32_j31" to="j31_j21" fromLane="1" toLane="1" via=":j31_0_0" tl="j31" linkIndex="0" dir="r" state="o"/>
    <connection from="j32_j31" to="j31_j30" fromLane="1" toLane="1" via=":j31_1_0" tl="j31" linkIndex="1" dir="s" state="o"/>

    <connection from=":j00_0" to="j00_j10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j00_1" to="j00_j01" fromLane="0" toLane="1" via=":j00_2_0" dir="r" state="m"/>
    <connection from=":j00_2" to="j00_j01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j01_0" to="j01_j00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j01_1" to="j01_j11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j01_2" to="j01_j02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j01_3" to="j01_j00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j01_4" to="j01_j11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j01_5" to="j01_j02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j02_0" to="j02_j01" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j02_1" to="j02_j12" fromLane="0" toLane="1" via=":j02_2_0" dir="r" state="m"/>
    <connection from=":j02_2" to="j02_j12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j10_0" to="j10_j00" fromLane="0" toLane="1" via=":j10_6_0" dir="r" state="m"/>
    <connection from=":j10_6" to="j10_j00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j10_1" to="j10_j20" fromLane="0" toLane="1" via=":j10_7_0" dir="l" state="m"/>
    <connection from=":j10_7" to="j10_j20" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j10_2" to="j10_j11" fromLane="0" toLane="1" via=":j10_8_0" dir="r" state="m"/>
    <connection from=":j10_8" to="j10_j11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j10_3" to="j10_j00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j10_4" to="j10_j20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j10_5" to="j10_j11" fromLane="0" toLane="1" via=":j10_9_0" dir="l" state="m"/>
    <connection from=":j10_9" to="j10_j11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j11_0" to="j11_j01" fromLane="0" toLane="1" via=":j11_12_0" dir="r" state="m"/>
    <connection from=":j11_12" to="j11_j01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j11_1" to="j11_j10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j11_2" to="j11_j21" fromLane="0" toLane="1" via=":j11_13_0" dir="l" state="m"/>
    <connection from=":j11_13" to="j11_j21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j11_3" to="j11_j12" fromLane="0" toLane="1" via=":j11_14_0" dir="r" state="m"/>
    <connection from=":j11_14" to="j11_j12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j11_4" to="j11_j01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j11_5" to="j11_j10" fromLane="0" toLane="1" via=":j11_15_0" dir="l" state="m"/>
    <connection from=":j11_15" to="j11_j10" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j11_6" to="j11_j21" fromLane="0" toLane="1" via=":j11_16_0" dir="r" state="m"/>
    <connection from=":j11_16" to="j11_j21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j11_7" to="j11_j12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j11_8" to="j11_j01" fromLane="0" toLane="1" via=":j11_17_0" dir="l" state="m"/>
    <connection from=":j11_17" to="j11_j01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j11_9" to="j11_j10" fromLane="0" toLane="1" via=":j11_18_0" dir="r" state="m"/>
    <connection from=":j11_18" to="j11_j10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j11_10" to="j11_j21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j11_11" to="j11_j12" fromLane="0" toLane="1" via=":j11_19_0" dir="l" state="m"/>
    <connection from=":j11_19" to="j11_j12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j12_0" to="j12_j02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j12_1" to="j12_j11" fromLane="0" toLane="1" via=":j12_6_0" dir="l" state="m"/>
    <connection from=":j12_6" to="j12_j11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j12_2" to="j12_j22" fromLane="0" toLane="1" via=":j12_7_0" dir="r" state="m"/>
    <connection from=":j12_7" to="j12_j22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j12_3" to="j12_j02" fromLane="0" toLane="1" via=":j12_8_0" dir="l" state="m"/>
    <connection from=":j12_8" to="j12_j02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j12_4" to="j12_j11" fromLane="0" toLane="1" via=":j12_9_0" dir="r" state="m"/>
    <connection from=":j12_9" to="j12_j11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j12_5" to="j12_j22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_0" to="j20_j10" fromLane="0" toLane="1" via=":j20_6_0" dir="r" state="m"/>
    <connection from=":j20_6" to="j20_j10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j20_1" to="j20_j30" fromLane="0" toLane="1" via=":j20_7_0" dir="l" state="m"/>
    <connection from=":j20_7" to="j20_j30" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j20_2" to="j20_j21" fromLane="0" toLane="1" via=":j20_8_0" dir="r" state="m"/>
    <connection from=":j20_8" to="j20_j21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j20_3" to="j20_j10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_4" to="j20_j30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_5" to="j20_j21" fromLane="0" toLane="1" via=":j20_9_0" dir="l" state="m"/>
    <connection from=":j20_9" to="j20_j21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j21_0" to="j21_j11" fromLane="0" toLane="1" via=":j21_12_0" dir="r" state="m"/>
    <connection from=":j21_12" to="j21_j11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j21_1" to="j21_j20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_2" to="j21_j31" fromLane="0" toLane="1" via=":j21_13_0" dir="l" state="m"/>
    <connection from=":j21_13" to="j21_j31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j21_3" to="j21_j22" fromLane="0" toLane="1" via=":j21_14_0" dir="r" state="m"/>
    <connection from=":j21_14" to="j21_j22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j21_4" to="j21_j11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_5" to="j21_j20" fromLane="0" toLane="1" via=":j21_15_0" dir="l" state="m"/>
    <connection from=":j21_15" to="j21_j20" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j21_6" to="j21_j31" fromLane="0" toLane="1" via=":j21_16_0" dir="r" state="m"/>
    <connection from=":j21_16" to="j21_j31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j21_7" to="j21_j22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_8" to="j21_j11" fromLane="0" toLane="1" via=":j21_17_0" dir="l" state="m"/>
    <connection from=":j21_17" to="j21_j11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j21_9" to="j21_j20" fromLane="0" toLane="1" via=":j21_18_0" dir="r" state="m"/>
    <connection from=":j21_18" to="j21_j20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j21_10" to="j21_j31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_11" to="j21_j22" fromLane="0" toLane="1" via=":j21_19_0" dir="l" state="m"/>
    <connection from=":j21_19" to="j21_j22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j22_0" to="j22_j12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j22_1" to="j22_j21" fromLane="0" toLane="1" via=":j22_6_0" dir="l" state="m"/>
    <connection from=":j22_6" to="j22_j21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j22_2" to="j22_j32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j22_3" to="j22_j12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j22_4" to="j22_j21" fromLane="0" toLane="1" via=":j22_7_0" dir="r" state="m"/>
    <connection from=":j22_7" to="j22_j21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j22_5" to="j22_j32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j30_0" to="j30_j20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j30_1" to="j30_j31" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j31_0" to="j31_j21" fromLane="0" toLane="1" via=":j31_6_0" dir="r" state="m"/>
    <connection from=":j31_6" to="j31_j21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j31_1" to="j31_j30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j31_2" to="j31_j32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j31_3" to="j31_j21" fromLane="0" toLane="1" via=":j31_7_0" dir="l" state="m"/>
    <connection from=":j31_7" to="j31_j21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j31_4" to="j31_j30" fromLane="0" toLane="1" via=":j31_8_0" dir="r" state="m"/>
    <connection from=":j31_8" to="j31_j30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j31_5" to="j31_j32" fromLane="0" toLane="1" via=":j31_9_0" dir="l" state="m"/>
    <connection from=":j31_9" to="j31_j32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j32_0" to="j32_j22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j32_1" to="j32_j31" fromLane="0" toLane="1" via=":j32_2_0" dir="r" state="m"/>
    <connection from=":j32_2" to="j32_j31" fromLane="0" toLane="1" dir="r" state="m"/>

    <connection from=":j00_c0" to=":j00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j00_w0" to="j00_j10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j01_j00" to=":j00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j00_w1" to=":j00_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j00_w1" to="j00_j01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j10_j00" to=":j00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_c0" to=":j01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_c1" to=":j01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_c2" to=":j01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_w0" to=":j01_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j01_w0" to="j01_j00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j02_j01" to=":j01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_w1" to=":j01_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j01_w1" to="j01_j02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j11_j01" to=":j01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_w2" to=":j01_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j01_w2" to="j01_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j00_j01" to=":j01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_c0" to=":j02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_w0" to="j02_j01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j12_j02" to=":j02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_w1" to=":j02_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j02_w1" to="j02_j12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j01_j02" to=":j02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_c0" to=":j10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_c1" to=":j10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_c2" to=":j10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_w0" to=":j10_c2" fromLane="0" toLane="0" tl="j10" linkIndex="8" dir="s" state="M"/>
    <connection from=":j10_w0" to="j10_j00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j11_j10" to=":j10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_w1" to=":j10_c0" fromLane="0" toLane="0" tl="j10" linkIndex="6" dir="s" state="M"/>
    <connection from=":j10_w1" to="j10_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j20_j10" to=":j10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_w2" to=":j10_c1" fromLane="0" toLane="0" tl="j10" linkIndex="7" dir="s" state="M"/>
    <connection from=":j10_w2" to="j10_j20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j00_j10" to=":j10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_c0" to=":j11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_c1" to=":j11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_c2" to=":j11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_c3" to=":j11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_w0" to=":j11_c3" fromLane="0" toLane="0" tl="j11" linkIndex="15" dir="s" state="M"/>
    <connection from=":j11_w0" to="j11_j01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j12_j11" to=":j11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_w1" to=":j11_c0" fromLane="0" toLane="0" tl="j11" linkIndex="12" dir="s" state="M"/>
    <connection from=":j11_w1" to="j11_j12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j21_j11" to=":j11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_w2" to=":j11_c1" fromLane="0" toLane="0" tl="j11" linkIndex="13" dir="s" state="M"/>
    <connection from=":j11_w2" to="j11_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j10_j11" to=":j11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_w3" to=":j11_c2" fromLane="0" toLane="0" tl="j11" linkIndex="14" dir="s" state="M"/>
    <connection from=":j11_w3" to="j11_j10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j01_j11" to=":j11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_c0" to=":j12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_c1" to=":j12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_c2" to=":j12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_w0" to=":j12_c2" fromLane="0" toLane="0" tl="j12" linkIndex="8" dir="s" state="M"/>
    <connection from=":j12_w0" to="j12_j02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j22_j12" to=":j12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_w1" to=":j12_c0" fromLane="0" toLane="0" tl="j12" linkIndex="6" dir="s" state="M"/>
    <connection from=":j12_w1" to="j12_j22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j11_j12" to=":j12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_w2" to=":j12_c1" fromLane="0" toLane="0" tl="j12" linkIndex="7" dir="s" state="M"/>
    <connection from=":j12_w2" to="j12_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j02_j12" to=":j12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_c0" to=":j20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_c1" to=":j20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_c2" to=":j20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_w0" to=":j20_c2" fromLane="0" toLane="0" tl="j20" linkIndex="8" dir="s" state="M"/>
    <connection from=":j20_w0" to="j20_j10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j21_j20" to=":j20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_w1" to=":j20_c0" fromLane="0" toLane="0" tl="j20" linkIndex="6" dir="s" state="M"/>
    <connection from=":j20_w1" to="j20_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j30_j20" to=":j20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_w2" to=":j20_c1" fromLane="0" toLane="0" tl="j20" linkIndex="7" dir="s" state="M"/>
    <connection from=":j20_w2" to="j20_j30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j10_j20" to=":j20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_c0" to=":j21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_c1" to=":j21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_c2" to=":j21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_c3" to=":j21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_w0" to=":j21_c3" fromLane="0" toLane="0" tl="j21" linkIndex="15" dir="s" state="M"/>
    <connection from=":j21_w0" to="j21_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j22_j21" to=":j21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_w1" to=":j21_c0" fromLane="0" toLane="0" tl="j21" linkIndex="12" dir="s" state="M"/>
    <connection from=":j21_w1" to="j21_j22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j31_j21" to=":j21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_w2" to=":j21_c1" fromLane="0" toLane="0" tl="j21" linkIndex="13" dir="s" state="M"/>
    <connection from=":j21_w2" to="j21_j31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j20_j21" to=":j21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_w3" to=":j21_c2" fromLane="0" toLane="0" tl="j21" linkIndex="14" dir="s" state="M"/>
    <connection from=":j21_w3" to="j21_j20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j11_j21" to=":j21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_c0" to=":j22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_c1" to=":j22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_c2" to=":j22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_w0" to=":j22_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j22_w0" to="j22_j12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j32_j22" to=":j22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_w1" to=":j22_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j22_w1" to="j22_j32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j21_j22" to=":j22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_w2" to=":j22_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j22_w2" to="j22_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j12_j22" to=":j22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_c0" to=":j30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_w0" to="j30_j20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j31_j30" to=":j30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_w1" to=":j30_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j30_w1" to="j30_j31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j20_j30" to=":j30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_c0" to=":j31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_c1" to=":j31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_c2" to=":j31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_w0" to=":j31_c2" fromLane="0" toLane="0" tl="j31" linkIndex="8" dir="s" state="M"/>
    <connection from=":j31_w0" to="j31_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j32_j31" to=":j31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_w1" to=":j31_c0" fromLane="0" toLane="0" tl="j31" linkIndex="6" dir="s" state="M"/>
    <connection from=":j31_w1" to="j31_j32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j30_j31" to=":j31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_w2" to=":j31_c1" fromLane="0" toLane="0" tl="j31" linkIndex="7" dir="s" state="M"/>
    <connection from=":j31_w2" to="j31_j30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j21_j31" to=":j31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_c0" to=":j32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_w0" to="j32_j22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j31_j32" to=":j32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_w1" to=":j32_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j32_w1" to="j32_j31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j22_j32" to=":j32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
