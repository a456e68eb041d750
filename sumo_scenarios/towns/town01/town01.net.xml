<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T07:02:16.968448+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/sumo_scenarios/towns/town01/town01.nod.xml"/>
        <edge-files value="/work/main/sumo_scenarios/towns/town01/town01.edg.xml"/>
    </input>

    <output>
        <output-file value="/tmp/tmp3mftp6xl/town01.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="0.00,0.00,400.00,330.00" origBoundary="0.00,0.00,400.00,330.00" projParameter="!"/>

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
        <lane id=":j00_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,4.00 -3.50,4.00" outlineShape="3.50,6.00 -3.50,6.00 -3.31,3.48 -2.90,2.00 -3.50,2.00 3.50,2.00 5.62,3.53 5.34,3.55 4.78,3.70 4.32,3.96 3.96,4.32 3.70,4.78 3.55,5.34"/>
    </edge>
    <edge id=":j00_w0" function="walkingarea">
        <lane id=":j00_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.16" width="4.00" shape="6.00,-3.50 6.00,-6.00 2.82,-5.76 0.12,-5.02 -2.08,-3.80 -3.80,-2.08 -5.02,0.12 -5.76,2.82 -6.00,6.00 -3.50,6.00 -3.31,3.48 -2.72,1.35 -1.76,-0.40 -0.40,-1.76 1.35,-2.72 3.48,-3.31"/>
    </edge>
    <edge id=":j00_w1" function="walkingarea">
        <lane id=":j00_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="3.50,6.00 6.00,6.00 6.00,3.50 5.34,3.55 4.78,3.70 4.32,3.96 3.96,4.32 3.70,4.78 3.55,5.34"/>
    </edge>
    <edge id=":j01_0" function="internal">
        <lane id=":j01_0_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="-1.75,119.50 -1.75,100.50"/>
    </edge>
    <edge id=":j01_1" function="internal">
        <lane id=":j01_1_0" index="0" disallow="pedestrian" speed="8.33" length="18.14" width="3.50" shape="-1.75,119.50 -1.05,114.58 1.06,111.06 4.58,108.95 9.50,108.25"/>
    </edge>
    <edge id=":j01_2" function="internal">
        <lane id=":j01_2_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="9.50,111.75 6.11,112.23 3.69,113.69 2.23,116.11 1.75,119.50"/>
    </edge>
    <edge id=":j01_3" function="internal">
        <lane id=":j01_3_0" index="0" disallow="pedestrian" speed="8.33" length="18.14" width="3.50" shape="9.50,111.75 4.58,111.05 1.06,108.94 -1.05,105.42 -1.75,100.50"/>
    </edge>
    <edge id=":j01_4" function="internal">
        <lane id=":j01_4_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="1.75,100.50 2.23,103.89 3.69,106.31 6.11,107.77 9.50,108.25"/>
    </edge>
    <edge id=":j01_5" function="internal">
        <lane id=":j01_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="1.75,100.50 1.75,119.50"/>
    </edge>
    <edge id=":j01_c0" function="crossing" crossingEdges="j01_j02 j02_j01">
        <lane id=":j01_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,117.50 -3.50,117.50" outlineShape="3.50,119.50 -3.50,119.50 -3.50,115.50 4.58,115.50 3.99,116.56 3.62,117.91"/>
    </edge>
    <edge id=":j01_c1" function="crossing" crossingEdges="j01_j11 j11_j01">
        <lane id=":j01_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="7.50,106.50 7.50,113.50" outlineShape="9.50,106.40 9.50,113.60 7.91,113.62 6.56,113.99 5.50,114.58 5.50,105.42 6.56,106.01 7.91,106.38"/>
    </edge>
    <edge id=":j01_c2" function="crossing" crossingEdges="j01_j00 j00_j01">
        <lane id=":j01_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,102.50 3.50,102.50" outlineShape="-3.50,100.50 3.50,100.50 3.62,102.09 3.99,103.44 4.58,104.50 -3.50,104.50"/>
    </edge>
    <edge id=":j01_w0" function="walkingarea">
        <lane id=":j01_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="-3.50,104.50 -3.50,100.50 -6.00,100.50 -6.00,119.50 -3.50,119.50 -3.50,115.50"/>
    </edge>
    <edge id=":j01_w1" function="walkingarea">
        <lane id=":j01_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="3.50,119.50 6.00,119.50 9.50,116.00 9.50,113.50 7.91,113.62 6.56,113.99 5.46,114.60 4.60,115.46 3.99,116.56 3.62,117.91"/>
    </edge>
    <edge id=":j01_w2" function="walkingarea">
        <lane id=":j01_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="9.50,106.50 9.50,104.00 6.00,100.50 3.50,100.50 3.62,102.09 3.99,103.44 4.60,104.54 5.46,105.40 6.56,106.01 7.91,106.38"/>
    </edge>
    <edge id=":j02_0" function="internal">
        <lane id=":j02_0_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="-1.75,229.50 -1.75,210.50"/>
    </edge>
    <edge id=":j02_1" function="internal">
        <lane id=":j02_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="-1.75,229.50 -1.05,224.58 -0.96,224.43"/>
    </edge>
    <edge id=":j02_6" function="internal">
        <lane id=":j02_6_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="-0.96,224.43 1.06,221.06 4.58,218.95 9.50,218.25"/>
    </edge>
    <edge id=":j02_2" function="internal">
        <lane id=":j02_2_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="9.50,221.75 6.11,222.23 3.69,223.69 2.60,225.50"/>
    </edge>
    <edge id=":j02_3" function="internal">
        <lane id=":j02_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" width="3.50" shape="9.50,221.75 4.58,221.05 1.06,218.94 -1.05,215.42 -1.18,214.50"/>
    </edge>
    <edge id=":j02_7" function="internal">
        <lane id=":j02_7_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="2.60,225.50 2.23,226.11 1.75,229.50"/>
    </edge>
    <edge id=":j02_8" function="internal">
        <lane id=":j02_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="-1.18,214.50 -1.75,210.50"/>
    </edge>
    <edge id=":j02_4" function="internal">
        <lane id=":j02_4_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="1.75,210.50 2.23,213.89 3.69,216.31 5.50,217.40"/>
    </edge>
    <edge id=":j02_5" function="internal">
        <lane id=":j02_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="1.75,210.50 1.75,229.50"/>
    </edge>
    <edge id=":j02_9" function="internal">
        <lane id=":j02_9_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="5.50,217.40 6.11,217.77 9.50,218.25"/>
    </edge>
    <edge id=":j02_c0" function="crossing" crossingEdges="j02_j03 j03_j02">
        <lane id=":j02_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="3.50,227.50 -3.50,227.50" outlineShape="3.50,229.50 -3.50,229.50 -3.50,225.50 4.58,225.50 3.99,226.56 3.62,227.91"/>
    </edge>
    <edge id=":j02_c1" function="crossing" crossingEdges="j02_j12 j12_j02">
        <lane id=":j02_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="7.50,216.50 7.50,223.50" outlineShape="9.50,216.40 9.50,223.60 7.91,223.62 6.56,223.99 5.50,224.58 5.50,215.42 6.56,216.01 7.91,216.38"/>
    </edge>
    <edge id=":j02_c2" function="crossing" crossingEdges="j02_j01 j01_j02">
        <lane id=":j02_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="-3.50,212.50 3.50,212.50" outlineShape="-3.50,210.50 3.50,210.50 3.62,212.09 3.99,213.44 4.58,214.50 -3.50,214.50"/>
    </edge>
    <edge id=":j02_w0" function="walkingarea">
        <lane id=":j02_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="-3.50,214.50 -3.50,210.50 -6.00,210.50 -6.00,229.50 -3.50,229.50 -3.50,225.50"/>
    </edge>
    <edge id=":j02_w1" function="walkingarea">
        <lane id=":j02_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="3.50,229.50 6.00,229.50 9.50,226.00 9.50,223.50 7.91,223.62 6.56,223.99 5.46,224.60 4.60,225.46 3.99,226.56 3.62,227.91"/>
    </edge>
    <edge id=":j02_w2" function="walkingarea">
        <lane id=":j02_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="9.50,216.50 9.50,214.00 6.00,210.50 3.50,210.50 3.62,212.09 3.99,213.44 4.60,214.54 5.46,215.40 6.56,216.01 7.91,216.38"/>
    </edge>
    <edge id=":j03_0" function="internal">
        <lane id=":j03_0_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="6.00,331.75 2.61,331.27 0.19,329.81 -1.27,327.39 -1.75,324.00"/>
    </edge>
    <edge id=":j03_1" function="internal">
        <lane id=":j03_1_0" index="0" disallow="pedestrian" speed="5.80" length="1.77" width="3.50" shape="1.75,324.00 2.00,325.75"/>
    </edge>
    <edge id=":j03_2" function="internal">
        <lane id=":j03_2_0" index="0" disallow="pedestrian" speed="5.80" length="5.09" width="3.50" shape="2.00,325.75 2.02,325.86 2.81,327.19 4.14,327.98 6.00,328.25"/>
    </edge>
    <edge id=":j03_c0" function="crossing" crossingEdges="j03_j13 j13_j03">
        <lane id=":j03_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="4.00,326.50 4.00,333.50" outlineShape="6.00,326.50 6.00,333.50 3.48,333.31 2.00,332.90 2.00,333.50 2.00,326.50 3.53,324.38 3.55,324.66 3.70,325.22 3.96,325.68 4.32,326.04 4.78,326.30 5.34,326.45"/>
    </edge>
    <edge id=":j03_w0" function="walkingarea">
        <lane id=":j03_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.16" width="4.00" shape="-3.50,324.00 -6.00,324.00 -5.76,327.18 -5.02,329.88 -3.80,332.08 -2.08,333.80 0.12,335.02 2.82,335.76 6.00,336.00 6.00,333.50 3.48,333.31 1.35,332.72 -0.40,331.76 -1.76,330.40 -2.72,328.65 -3.31,326.52"/>
    </edge>
    <edge id=":j03_w1" function="walkingarea">
        <lane id=":j03_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="6.00,326.50 6.00,324.00 3.50,324.00 3.55,324.66 3.70,325.22 3.96,325.68 4.32,326.04 4.78,326.30 5.34,326.45"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="98.25,9.50 97.77,6.11 96.31,3.69 94.50,2.60"/>
    </edge>
    <edge id=":j10_1" function="internal">
        <lane id=":j10_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" width="3.50" shape="98.25,9.50 98.95,4.58 101.06,1.06 104.58,-1.05 105.50,-1.18"/>
    </edge>
    <edge id=":j10_6" function="internal">
        <lane id=":j10_6_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="94.50,2.60 93.89,2.23 90.50,1.75"/>
    </edge>
    <edge id=":j10_7" function="internal">
        <lane id=":j10_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="105.50,-1.18 109.50,-1.75"/>
    </edge>
    <edge id=":j10_2" function="internal">
        <lane id=":j10_2_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="109.50,1.75 106.11,2.23 103.69,3.69 102.60,5.50"/>
    </edge>
    <edge id=":j10_3" function="internal">
        <lane id=":j10_3_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="109.50,1.75 90.50,1.75"/>
    </edge>
    <edge id=":j10_8" function="internal">
        <lane id=":j10_8_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="102.60,5.50 102.23,6.11 101.75,9.50"/>
    </edge>
    <edge id=":j10_4" function="internal">
        <lane id=":j10_4_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="90.50,-1.75 109.50,-1.75"/>
    </edge>
    <edge id=":j10_5" function="internal">
        <lane id=":j10_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="90.50,-1.75 95.42,-1.05 95.57,-0.96"/>
    </edge>
    <edge id=":j10_9" function="internal">
        <lane id=":j10_9_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="95.57,-0.96 98.94,1.06 101.05,4.58 101.75,9.50"/>
    </edge>
    <edge id=":j10_c0" function="crossing" crossingEdges="j10_j11 j11_j10">
        <lane id=":j10_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,7.50 96.50,7.50" outlineShape="103.60,9.50 96.40,9.50 96.38,7.91 96.01,6.56 95.42,5.50 104.58,5.50 103.99,6.56 103.62,7.91"/>
    </edge>
    <edge id=":j10_c1" function="crossing" crossingEdges="j10_j20 j20_j10">
        <lane id=":j10_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="107.50,-3.50 107.50,3.50" outlineShape="109.50,-3.50 109.50,3.60 109.50,3.50 107.91,3.62 106.56,3.99 105.50,4.58 105.50,-3.50"/>
    </edge>
    <edge id=":j10_c2" function="crossing" crossingEdges="j10_j00 j00_j10">
        <lane id=":j10_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="92.50,3.50 92.50,-3.50" outlineShape="90.50,3.50 90.50,-3.50 94.50,-3.50 94.50,4.58 93.44,3.99 92.09,3.62"/>
    </edge>
    <edge id=":j10_w0" function="walkingarea">
        <lane id=":j10_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="90.50,3.50 90.50,6.00 94.00,9.50 96.50,9.50 96.38,7.91 96.01,6.56 95.40,5.46 94.54,4.60 93.44,3.99 92.09,3.62"/>
    </edge>
    <edge id=":j10_w1" function="walkingarea">
        <lane id=":j10_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="103.50,9.50 106.00,9.50 109.50,6.00 109.50,3.50 107.91,3.62 106.56,3.99 105.46,4.60 104.60,5.46 103.99,6.56 103.62,7.91"/>
    </edge>
    <edge id=":j10_w2" function="walkingarea">
        <lane id=":j10_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="105.50,-3.50 109.50,-3.50 109.50,-6.00 90.50,-6.00 90.50,-3.50 94.50,-3.50"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="98.25,119.50 97.77,116.11 96.31,113.69 94.50,112.60"/>
    </edge>
    <edge id=":j11_1" function="internal">
        <lane id=":j11_1_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="98.25,119.50 98.25,100.50"/>
    </edge>
    <edge id=":j11_2" function="internal">
        <lane id=":j11_2_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="98.25,119.50 98.95,114.58 99.04,114.43"/>
    </edge>
    <edge id=":j11_12" function="internal">
        <lane id=":j11_12_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="94.50,112.60 93.89,112.23 90.50,111.75"/>
    </edge>
    <edge id=":j11_13" function="internal">
        <lane id=":j11_13_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="99.04,114.43 101.06,111.06 104.58,108.95 109.50,108.25"/>
    </edge>
    <edge id=":j11_3" function="internal">
        <lane id=":j11_3_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="109.50,111.75 106.11,112.23 103.69,113.69 102.60,115.50"/>
    </edge>
    <edge id=":j11_4" function="internal">
        <lane id=":j11_4_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="109.50,111.75 90.50,111.75"/>
    </edge>
    <edge id=":j11_5" function="internal">
        <lane id=":j11_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="109.50,111.75 104.58,111.05 104.43,110.96"/>
    </edge>
    <edge id=":j11_14" function="internal">
        <lane id=":j11_14_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="102.60,115.50 102.23,116.11 101.75,119.50"/>
    </edge>
    <edge id=":j11_15" function="internal">
        <lane id=":j11_15_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="104.43,110.96 101.06,108.94 98.95,105.42 98.25,100.50"/>
    </edge>
    <edge id=":j11_6" function="internal">
        <lane id=":j11_6_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="101.75,100.50 102.23,103.89 103.69,106.31 105.50,107.40"/>
    </edge>
    <edge id=":j11_7" function="internal">
        <lane id=":j11_7_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="101.75,100.50 101.75,119.50"/>
    </edge>
    <edge id=":j11_8" function="internal">
        <lane id=":j11_8_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="101.75,100.50 101.05,105.42 100.96,105.57"/>
    </edge>
    <edge id=":j11_16" function="internal">
        <lane id=":j11_16_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="105.50,107.40 106.11,107.77 109.50,108.25"/>
    </edge>
    <edge id=":j11_17" function="internal">
        <lane id=":j11_17_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="100.96,105.57 98.94,108.94 95.42,111.05 90.50,111.75"/>
    </edge>
    <edge id=":j11_9" function="internal">
        <lane id=":j11_9_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="90.50,108.25 93.89,107.77 96.31,106.31 97.40,104.50"/>
    </edge>
    <edge id=":j11_10" function="internal">
        <lane id=":j11_10_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="90.50,108.25 109.50,108.25"/>
    </edge>
    <edge id=":j11_11" function="internal">
        <lane id=":j11_11_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="90.50,108.25 95.42,108.95 95.57,109.04"/>
    </edge>
    <edge id=":j11_18" function="internal">
        <lane id=":j11_18_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="97.40,104.50 97.77,103.89 98.25,100.50"/>
    </edge>
    <edge id=":j11_19" function="internal">
        <lane id=":j11_19_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="95.57,109.04 98.94,111.06 101.05,114.58 101.75,119.50"/>
    </edge>
    <edge id=":j11_c0" function="crossing" crossingEdges="j11_j12 j12_j11">
        <lane id=":j11_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,117.50 96.50,117.50" outlineShape="103.60,119.50 96.40,119.50 96.38,117.91 96.01,116.56 95.42,115.50 104.58,115.50 103.99,116.56 103.62,117.91"/>
    </edge>
    <edge id=":j11_c1" function="crossing" crossingEdges="j11_j21 j21_j11">
        <lane id=":j11_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="107.50,106.50 107.50,113.50" outlineShape="109.50,106.40 109.50,113.60 107.91,113.62 106.56,113.99 105.50,114.58 105.50,105.42 106.56,106.01 107.91,106.38"/>
    </edge>
    <edge id=":j11_c2" function="crossing" crossingEdges="j11_j10 j10_j11">
        <lane id=":j11_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,102.50 103.50,102.50" outlineShape="96.40,100.50 103.60,100.50 103.62,102.09 103.99,103.44 104.58,104.50 95.42,104.50 96.01,103.44 96.38,102.09"/>
    </edge>
    <edge id=":j11_c3" function="crossing" crossingEdges="j11_j01 j01_j11">
        <lane id=":j11_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="92.50,113.50 92.50,106.50" outlineShape="90.50,113.60 90.50,106.40 92.09,106.38 93.44,106.01 94.50,105.42 94.50,114.58 93.44,113.99 92.09,113.62"/>
    </edge>
    <edge id=":j11_w0" function="walkingarea">
        <lane id=":j11_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="90.50,113.50 90.50,116.00 94.00,119.50 96.50,119.50 96.38,117.91 96.01,116.56 95.40,115.46 94.54,114.60 93.44,113.99 92.09,113.62"/>
    </edge>
    <edge id=":j11_w1" function="walkingarea">
        <lane id=":j11_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="103.50,119.50 106.00,119.50 109.50,116.00 109.50,113.50 107.91,113.62 106.56,113.99 105.46,114.60 104.60,115.46 103.99,116.56 103.62,117.91"/>
    </edge>
    <edge id=":j11_w2" function="walkingarea">
        <lane id=":j11_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="109.50,106.50 109.50,104.00 106.00,100.50 103.50,100.50 103.62,102.09 103.99,103.44 104.60,104.54 105.46,105.40 106.56,106.01 107.91,106.38"/>
    </edge>
    <edge id=":j11_w3" function="walkingarea">
        <lane id=":j11_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="96.50,100.50 94.00,100.50 90.50,104.00 90.50,106.50 92.09,106.38 93.44,106.01 94.54,105.40 95.40,104.54 96.01,103.44 96.38,102.09"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="98.25,229.50 97.77,226.11 96.31,223.69 94.50,222.60"/>
    </edge>
    <edge id=":j12_1" function="internal">
        <lane id=":j12_1_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="98.25,229.50 98.25,210.50"/>
    </edge>
    <edge id=":j12_2" function="internal">
        <lane id=":j12_2_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="98.25,229.50 98.95,224.58 99.04,224.43"/>
    </edge>
    <edge id=":j12_12" function="internal">
        <lane id=":j12_12_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="94.50,222.60 93.89,222.23 90.50,221.75"/>
    </edge>
    <edge id=":j12_13" function="internal">
        <lane id=":j12_13_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="99.04,224.43 101.06,221.06 104.58,218.95 109.50,218.25"/>
    </edge>
    <edge id=":j12_3" function="internal">
        <lane id=":j12_3_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="109.50,221.75 106.11,222.23 103.69,223.69 102.60,225.50"/>
    </edge>
    <edge id=":j12_4" function="internal">
        <lane id=":j12_4_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="109.50,221.75 90.50,221.75"/>
    </edge>
    <edge id=":j12_5" function="internal">
        <lane id=":j12_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="109.50,221.75 104.58,221.05 104.43,220.96"/>
    </edge>
    <edge id=":j12_14" function="internal">
        <lane id=":j12_14_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="102.60,225.50 102.23,226.11 101.75,229.50"/>
    </edge>
    <edge id=":j12_15" function="internal">
        <lane id=":j12_15_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="104.43,220.96 101.06,218.94 98.95,215.42 98.25,210.50"/>
    </edge>
    <edge id=":j12_6" function="internal">
        <lane id=":j12_6_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="101.75,210.50 102.23,213.89 103.69,216.31 105.50,217.40"/>
    </edge>
    <edge id=":j12_7" function="internal">
        <lane id=":j12_7_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="101.75,210.50 101.75,229.50"/>
    </edge>
    <edge id=":j12_8" function="internal">
        <lane id=":j12_8_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="101.75,210.50 101.05,215.42 100.96,215.57"/>
    </edge>
    <edge id=":j12_16" function="internal">
        <lane id=":j12_16_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="105.50,217.40 106.11,217.77 109.50,218.25"/>
    </edge>
    <edge id=":j12_17" function="internal">
        <lane id=":j12_17_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="100.96,215.57 98.94,218.94 95.42,221.05 90.50,221.75"/>
    </edge>
    <edge id=":j12_9" function="internal">
        <lane id=":j12_9_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="90.50,218.25 93.89,217.77 96.31,216.31 97.40,214.50"/>
    </edge>
    <edge id=":j12_10" function="internal">
        <lane id=":j12_10_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="90.50,218.25 109.50,218.25"/>
    </edge>
    <edge id=":j12_11" function="internal">
        <lane id=":j12_11_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="90.50,218.25 95.42,218.95 95.57,219.04"/>
    </edge>
    <edge id=":j12_18" function="internal">
        <lane id=":j12_18_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="97.40,214.50 97.77,213.89 98.25,210.50"/>
    </edge>
    <edge id=":j12_19" function="internal">
        <lane id=":j12_19_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="95.57,219.04 98.94,221.06 101.05,224.58 101.75,229.50"/>
    </edge>
    <edge id=":j12_c0" function="crossing" crossingEdges="j12_j13 j13_j12">
        <lane id=":j12_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="103.50,227.50 96.50,227.50" outlineShape="103.60,229.50 96.40,229.50 96.38,227.91 96.01,226.56 95.42,225.50 104.58,225.50 103.99,226.56 103.62,227.91"/>
    </edge>
    <edge id=":j12_c1" function="crossing" crossingEdges="j12_j22 j22_j12">
        <lane id=":j12_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="107.50,216.50 107.50,223.50" outlineShape="109.50,216.40 109.50,223.60 107.91,223.62 106.56,223.99 105.50,224.58 105.50,215.42 106.56,216.01 107.91,216.38"/>
    </edge>
    <edge id=":j12_c2" function="crossing" crossingEdges="j12_j11 j11_j12">
        <lane id=":j12_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,212.50 103.50,212.50" outlineShape="96.40,210.50 103.60,210.50 103.62,212.09 103.99,213.44 104.58,214.50 95.42,214.50 96.01,213.44 96.38,212.09"/>
    </edge>
    <edge id=":j12_c3" function="crossing" crossingEdges="j12_j02 j02_j12">
        <lane id=":j12_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="92.50,223.50 92.50,216.50" outlineShape="90.50,223.60 90.50,216.40 92.09,216.38 93.44,216.01 94.50,215.42 94.50,224.58 93.44,223.99 92.09,223.62"/>
    </edge>
    <edge id=":j12_w0" function="walkingarea">
        <lane id=":j12_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="90.50,223.50 90.50,226.00 94.00,229.50 96.50,229.50 96.38,227.91 96.01,226.56 95.40,225.46 94.54,224.60 93.44,223.99 92.09,223.62"/>
    </edge>
    <edge id=":j12_w1" function="walkingarea">
        <lane id=":j12_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="103.50,229.50 106.00,229.50 109.50,226.00 109.50,223.50 107.91,223.62 106.56,223.99 105.46,224.60 104.60,225.46 103.99,226.56 103.62,227.91"/>
    </edge>
    <edge id=":j12_w2" function="walkingarea">
        <lane id=":j12_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="109.50,216.50 109.50,214.00 106.00,210.50 103.50,210.50 103.62,212.09 103.99,213.44 104.60,214.54 105.46,215.40 106.56,216.01 107.91,216.38"/>
    </edge>
    <edge id=":j12_w3" function="walkingarea">
        <lane id=":j12_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="96.50,210.50 94.00,210.50 90.50,214.00 90.50,216.50 92.09,216.38 93.44,216.01 94.54,215.40 95.40,214.54 96.01,213.44 96.38,212.09"/>
    </edge>
    <edge id=":j13_0" function="internal">
        <lane id=":j13_0_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="109.50,331.75 90.50,331.75"/>
    </edge>
    <edge id=":j13_1" function="internal">
        <lane id=":j13_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="109.50,331.75 104.58,331.05 104.43,330.96"/>
    </edge>
    <edge id=":j13_6" function="internal">
        <lane id=":j13_6_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="104.43,330.96 101.06,328.94 98.95,325.42 98.25,320.50"/>
    </edge>
    <edge id=":j13_2" function="internal">
        <lane id=":j13_2_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="101.75,320.50 102.23,323.89 103.69,326.31 105.50,327.40"/>
    </edge>
    <edge id=":j13_3" function="internal">
        <lane id=":j13_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" width="3.50" shape="101.75,320.50 101.05,325.42 98.94,328.94 95.42,331.05 94.50,331.18"/>
    </edge>
    <edge id=":j13_7" function="internal">
        <lane id=":j13_7_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="105.50,327.40 106.11,327.77 109.50,328.25"/>
    </edge>
    <edge id=":j13_8" function="internal">
        <lane id=":j13_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="94.50,331.18 90.50,331.75"/>
    </edge>
    <edge id=":j13_4" function="internal">
        <lane id=":j13_4_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="90.50,328.25 93.89,327.77 96.31,326.31 97.40,324.50"/>
    </edge>
    <edge id=":j13_5" function="internal">
        <lane id=":j13_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="90.50,328.25 109.50,328.25"/>
    </edge>
    <edge id=":j13_9" function="internal">
        <lane id=":j13_9_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="97.40,324.50 97.77,323.89 98.25,320.50"/>
    </edge>
    <edge id=":j13_c0" function="crossing" crossingEdges="j13_j23 j23_j13">
        <lane id=":j13_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="107.50,326.50 107.50,333.50" outlineShape="109.50,326.50 109.50,333.50 105.50,333.50 105.50,325.42 106.56,326.01 107.91,326.38"/>
    </edge>
    <edge id=":j13_c1" function="crossing" crossingEdges="j13_j12 j12_j13">
        <lane id=":j13_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="96.50,322.50 103.50,322.50" outlineShape="96.40,320.50 103.60,320.50 103.62,322.09 103.99,323.44 104.58,324.50 95.42,324.50 96.01,323.44 96.38,322.09"/>
    </edge>
    <edge id=":j13_c2" function="crossing" crossingEdges="j13_j03 j03_j13">
        <lane id=":j13_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="92.50,333.50 92.50,326.50" outlineShape="90.50,333.50 90.50,326.50 92.09,326.38 93.44,326.01 94.50,325.42 94.50,333.50"/>
    </edge>
    <edge id=":j13_w0" function="walkingarea">
        <lane id=":j13_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="94.50,333.50 90.50,333.50 90.50,336.00 109.50,336.00 109.50,333.50 105.50,333.50"/>
    </edge>
    <edge id=":j13_w1" function="walkingarea">
        <lane id=":j13_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="109.50,326.50 109.50,324.00 106.00,320.50 103.50,320.50 103.62,322.09 103.99,323.44 104.60,324.54 105.46,325.40 106.56,326.01 107.91,326.38"/>
    </edge>
    <edge id=":j13_w2" function="walkingarea">
        <lane id=":j13_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="96.50,320.50 94.00,320.50 90.50,324.00 90.50,326.50 92.09,326.38 93.44,326.01 94.54,325.40 95.40,324.54 96.01,323.44 96.38,322.09"/>
    </edge>
    <edge id=":j20_0" function="internal">
        <lane id=":j20_0_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="198.25,9.50 197.77,6.11 196.31,3.69 193.89,2.23 190.50,1.75"/>
    </edge>
    <edge id=":j20_1" function="internal">
        <lane id=":j20_1_0" index="0" disallow="pedestrian" speed="8.33" length="18.14" width="3.50" shape="198.25,9.50 198.95,4.58 201.06,1.06 204.58,-1.05 209.50,-1.75"/>
    </edge>
    <edge id=":j20_2" function="internal">
        <lane id=":j20_2_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="209.50,1.75 206.11,2.23 203.69,3.69 202.60,5.50"/>
    </edge>
    <edge id=":j20_3" function="internal">
        <lane id=":j20_3_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="209.50,1.75 190.50,1.75"/>
    </edge>
    <edge id=":j20_6" function="internal">
        <lane id=":j20_6_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="202.60,5.50 202.23,6.11 201.75,9.50"/>
    </edge>
    <edge id=":j20_4" function="internal">
        <lane id=":j20_4_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="190.50,-1.75 209.50,-1.75"/>
    </edge>
    <edge id=":j20_5" function="internal">
        <lane id=":j20_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="190.50,-1.75 195.42,-1.05 195.57,-0.96"/>
    </edge>
    <edge id=":j20_7" function="internal">
        <lane id=":j20_7_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="195.57,-0.96 198.94,1.06 201.05,4.58 201.75,9.50"/>
    </edge>
    <edge id=":j20_c0" function="crossing" crossingEdges="j20_j21 j21_j20">
        <lane id=":j20_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,7.50 196.50,7.50" outlineShape="203.60,9.50 196.40,9.50 196.38,7.91 196.01,6.56 195.42,5.50 204.58,5.50 203.99,6.56 203.62,7.91"/>
    </edge>
    <edge id=":j20_c1" function="crossing" crossingEdges="j20_j30 j30_j20">
        <lane id=":j20_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="207.50,-3.50 207.50,3.50" outlineShape="209.50,-3.50 209.50,3.60 209.50,3.50 207.91,3.62 206.56,3.99 205.50,4.58 205.50,-3.50"/>
    </edge>
    <edge id=":j20_c2" function="crossing" crossingEdges="j20_j10 j10_j20">
        <lane id=":j20_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="192.50,3.50 192.50,-3.50" outlineShape="190.50,3.50 190.50,-3.50 194.50,-3.50 194.50,4.58 193.44,3.99 192.09,3.62"/>
    </edge>
    <edge id=":j20_w0" function="walkingarea">
        <lane id=":j20_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="190.50,3.50 190.50,6.00 194.00,9.50 196.50,9.50 196.38,7.91 196.01,6.56 195.40,5.46 194.54,4.60 193.44,3.99 192.09,3.62"/>
    </edge>
    <edge id=":j20_w1" function="walkingarea">
        <lane id=":j20_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="203.50,9.50 206.00,9.50 209.50,6.00 209.50,3.50 207.91,3.62 206.56,3.99 205.46,4.60 204.60,5.46 203.99,6.56 203.62,7.91"/>
    </edge>
    <edge id=":j20_w2" function="walkingarea">
        <lane id=":j20_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="205.50,-3.50 209.50,-3.50 209.50,-6.00 190.50,-6.00 190.50,-3.50 194.50,-3.50"/>
    </edge>
    <edge id=":j21_0" function="internal">
        <lane id=":j21_0_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="209.50,111.75 190.50,111.75"/>
    </edge>
    <edge id=":j21_1" function="internal">
        <lane id=":j21_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="209.50,111.75 204.58,111.05 204.43,110.96"/>
    </edge>
    <edge id=":j21_6" function="internal">
        <lane id=":j21_6_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="204.43,110.96 201.06,108.94 198.95,105.42 198.25,100.50"/>
    </edge>
    <edge id=":j21_2" function="internal">
        <lane id=":j21_2_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="201.75,100.50 202.23,103.89 203.69,106.31 205.50,107.40"/>
    </edge>
    <edge id=":j21_3" function="internal">
        <lane id=":j21_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" width="3.50" shape="201.75,100.50 201.05,105.42 198.94,108.94 195.42,111.05 194.50,111.18"/>
    </edge>
    <edge id=":j21_7" function="internal">
        <lane id=":j21_7_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="205.50,107.40 206.11,107.77 209.50,108.25"/>
    </edge>
    <edge id=":j21_8" function="internal">
        <lane id=":j21_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="194.50,111.18 190.50,111.75"/>
    </edge>
    <edge id=":j21_4" function="internal">
        <lane id=":j21_4_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="190.50,108.25 193.89,107.77 196.31,106.31 197.40,104.50"/>
    </edge>
    <edge id=":j21_5" function="internal">
        <lane id=":j21_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="190.50,108.25 209.50,108.25"/>
    </edge>
    <edge id=":j21_9" function="internal">
        <lane id=":j21_9_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="197.40,104.50 197.77,103.89 198.25,100.50"/>
    </edge>
    <edge id=":j21_c0" function="crossing" crossingEdges="j21_j31 j31_j21">
        <lane id=":j21_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="207.50,106.50 207.50,113.50" outlineShape="209.50,106.40 209.50,113.60 205.50,113.50 205.50,105.42 206.56,106.01 207.91,106.38"/>
    </edge>
    <edge id=":j21_c1" function="crossing" crossingEdges="j21_j20 j20_j21">
        <lane id=":j21_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,102.50 203.50,102.50" outlineShape="196.40,100.50 203.60,100.50 203.62,102.09 203.99,103.44 204.58,104.50 195.42,104.50 196.01,103.44 196.38,102.09"/>
    </edge>
    <edge id=":j21_c2" function="crossing" crossingEdges="j21_j11 j11_j21">
        <lane id=":j21_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="192.50,113.50 192.50,106.50" outlineShape="190.50,113.60 190.50,106.40 192.09,106.38 193.44,106.01 194.50,105.42 194.50,113.50"/>
    </edge>
    <edge id=":j21_w0" function="walkingarea">
        <lane id=":j21_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="194.50,113.50 190.50,113.50 190.50,116.00 209.50,116.00 209.50,113.50 205.50,113.50"/>
    </edge>
    <edge id=":j21_w1" function="walkingarea">
        <lane id=":j21_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="209.50,106.50 209.50,104.00 206.00,100.50 203.50,100.50 203.62,102.09 203.99,103.44 204.60,104.54 205.46,105.40 206.56,106.01 207.91,106.38"/>
    </edge>
    <edge id=":j21_w2" function="walkingarea">
        <lane id=":j21_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="196.50,100.50 194.00,100.50 190.50,104.00 190.50,106.50 192.09,106.38 193.44,106.01 194.54,105.40 195.40,104.54 196.01,103.44 196.38,102.09"/>
    </edge>
    <edge id=":j22_0" function="internal">
        <lane id=":j22_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="198.25,229.50 197.77,226.11 196.31,223.69 194.50,222.60"/>
    </edge>
    <edge id=":j22_1" function="internal">
        <lane id=":j22_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" width="3.50" shape="198.25,229.50 198.95,224.58 201.06,221.06 204.58,218.95 205.50,218.82"/>
    </edge>
    <edge id=":j22_6" function="internal">
        <lane id=":j22_6_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="194.50,222.60 193.89,222.23 190.50,221.75"/>
    </edge>
    <edge id=":j22_7" function="internal">
        <lane id=":j22_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="205.50,218.82 209.50,218.25"/>
    </edge>
    <edge id=":j22_2" function="internal">
        <lane id=":j22_2_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="209.50,221.75 206.11,222.23 203.69,223.69 202.60,225.50"/>
    </edge>
    <edge id=":j22_3" function="internal">
        <lane id=":j22_3_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="209.50,221.75 190.50,221.75"/>
    </edge>
    <edge id=":j22_8" function="internal">
        <lane id=":j22_8_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="202.60,225.50 202.23,226.11 201.75,229.50"/>
    </edge>
    <edge id=":j22_4" function="internal">
        <lane id=":j22_4_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="190.50,218.25 209.50,218.25"/>
    </edge>
    <edge id=":j22_5" function="internal">
        <lane id=":j22_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="190.50,218.25 195.42,218.95 195.57,219.04"/>
    </edge>
    <edge id=":j22_9" function="internal">
        <lane id=":j22_9_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="195.57,219.04 198.94,221.06 201.05,224.58 201.75,229.50"/>
    </edge>
    <edge id=":j22_c0" function="crossing" crossingEdges="j22_j23 j23_j22">
        <lane id=":j22_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="203.50,227.50 196.50,227.50" outlineShape="203.60,229.50 196.40,229.50 196.38,227.91 196.01,226.56 195.42,225.50 204.58,225.50 203.99,226.56 203.62,227.91"/>
    </edge>
    <edge id=":j22_c1" function="crossing" crossingEdges="j22_j32 j32_j22">
        <lane id=":j22_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="207.50,216.50 207.50,223.50" outlineShape="209.50,216.40 209.50,223.60 207.91,223.62 206.56,223.99 205.50,224.58 205.50,216.50"/>
    </edge>
    <edge id=":j22_c2" function="crossing" crossingEdges="j22_j12 j12_j22">
        <lane id=":j22_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="192.50,223.50 192.50,216.50" outlineShape="190.50,223.60 190.50,216.40 194.50,216.50 194.50,224.58 193.44,223.99 192.09,223.62"/>
    </edge>
    <edge id=":j22_w0" function="walkingarea">
        <lane id=":j22_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="190.50,223.50 190.50,226.00 194.00,229.50 196.50,229.50 196.38,227.91 196.01,226.56 195.40,225.46 194.54,224.60 193.44,223.99 192.09,223.62"/>
    </edge>
    <edge id=":j22_w1" function="walkingarea">
        <lane id=":j22_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="203.50,229.50 206.00,229.50 209.50,226.00 209.50,223.50 207.91,223.62 206.56,223.99 205.46,224.60 204.60,225.46 203.99,226.56 203.62,227.91"/>
    </edge>
    <edge id=":j22_w2" function="walkingarea">
        <lane id=":j22_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="205.50,216.50 209.50,216.50 209.50,214.00 190.50,214.00 190.50,216.50 194.50,216.50"/>
    </edge>
    <edge id=":j23_0" function="internal">
        <lane id=":j23_0_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="209.50,331.75 190.50,331.75"/>
    </edge>
    <edge id=":j23_1" function="internal">
        <lane id=":j23_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="209.50,331.75 204.58,331.05 204.43,330.96"/>
    </edge>
    <edge id=":j23_6" function="internal">
        <lane id=":j23_6_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="204.43,330.96 201.06,328.94 198.95,325.42 198.25,320.50"/>
    </edge>
    <edge id=":j23_2" function="internal">
        <lane id=":j23_2_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="201.75,320.50 202.23,323.89 203.69,326.31 206.11,327.77 209.50,328.25"/>
    </edge>
    <edge id=":j23_3" function="internal">
        <lane id=":j23_3_0" index="0" disallow="pedestrian" speed="8.33" length="18.14" width="3.50" shape="201.75,320.50 201.05,325.42 198.94,328.94 195.42,331.05 190.50,331.75"/>
    </edge>
    <edge id=":j23_4" function="internal">
        <lane id=":j23_4_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="190.50,328.25 193.89,327.77 196.31,326.31 197.40,324.50"/>
    </edge>
    <edge id=":j23_5" function="internal">
        <lane id=":j23_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="190.50,328.25 209.50,328.25"/>
    </edge>
    <edge id=":j23_7" function="internal">
        <lane id=":j23_7_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="197.40,324.50 197.77,323.89 198.25,320.50"/>
    </edge>
    <edge id=":j23_c0" function="crossing" crossingEdges="j23_j33 j33_j23">
        <lane id=":j23_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="207.50,326.50 207.50,333.50" outlineShape="209.50,326.50 209.50,333.50 205.50,333.50 205.50,325.42 206.56,326.01 207.91,326.38"/>
    </edge>
    <edge id=":j23_c1" function="crossing" crossingEdges="j23_j22 j22_j23">
        <lane id=":j23_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="196.50,322.50 203.50,322.50" outlineShape="196.40,320.50 203.60,320.50 203.62,322.09 203.99,323.44 204.58,324.50 195.42,324.50 196.01,323.44 196.38,322.09"/>
    </edge>
    <edge id=":j23_c2" function="crossing" crossingEdges="j23_j13 j13_j23">
        <lane id=":j23_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="192.50,333.50 192.50,326.50" outlineShape="190.50,333.50 190.50,326.50 192.09,326.38 193.44,326.01 194.50,325.42 194.50,333.50"/>
    </edge>
    <edge id=":j23_w0" function="walkingarea">
        <lane id=":j23_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="194.50,333.50 190.50,333.50 190.50,336.00 209.50,336.00 209.50,333.50 205.50,333.50"/>
    </edge>
    <edge id=":j23_w1" function="walkingarea">
        <lane id=":j23_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="209.50,326.50 209.50,324.00 206.00,320.50 203.50,320.50 203.62,322.09 203.99,323.44 204.60,324.54 205.46,325.40 206.56,326.01 207.91,326.38"/>
    </edge>
    <edge id=":j23_w2" function="walkingarea">
        <lane id=":j23_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="196.50,320.50 194.00,320.50 190.50,324.00 190.50,326.50 192.09,326.38 193.44,326.01 194.54,325.40 195.40,324.54 196.01,323.44 196.38,322.09"/>
    </edge>
    <edge id=":j30_0" function="internal">
        <lane id=":j30_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="298.25,9.50 297.77,6.11 296.31,3.69 294.50,2.60"/>
    </edge>
    <edge id=":j30_1" function="internal">
        <lane id=":j30_1_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" width="3.50" shape="298.25,9.50 298.95,4.58 301.06,1.06 304.58,-1.05 305.50,-1.18"/>
    </edge>
    <edge id=":j30_6" function="internal">
        <lane id=":j30_6_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="294.50,2.60 293.89,2.23 290.50,1.75"/>
    </edge>
    <edge id=":j30_7" function="internal">
        <lane id=":j30_7_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="305.50,-1.18 309.50,-1.75"/>
    </edge>
    <edge id=":j30_2" function="internal">
        <lane id=":j30_2_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="309.50,1.75 306.11,2.23 303.69,3.69 302.60,5.50"/>
    </edge>
    <edge id=":j30_3" function="internal">
        <lane id=":j30_3_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="309.50,1.75 290.50,1.75"/>
    </edge>
    <edge id=":j30_8" function="internal">
        <lane id=":j30_8_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="302.60,5.50 302.23,6.11 301.75,9.50"/>
    </edge>
    <edge id=":j30_4" function="internal">
        <lane id=":j30_4_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="290.50,-1.75 309.50,-1.75"/>
    </edge>
    <edge id=":j30_5" function="internal">
        <lane id=":j30_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="290.50,-1.75 295.42,-1.05 295.57,-0.96"/>
    </edge>
    <edge id=":j30_9" function="internal">
        <lane id=":j30_9_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="295.57,-0.96 298.94,1.06 301.05,4.58 301.75,9.50"/>
    </edge>
    <edge id=":j30_c0" function="crossing" crossingEdges="j30_j31 j31_j30">
        <lane id=":j30_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="303.50,7.50 296.50,7.50" outlineShape="303.50,9.50 296.50,9.50 296.38,7.91 296.01,6.56 295.42,5.50 304.58,5.50 303.99,6.56 303.62,7.91"/>
    </edge>
    <edge id=":j30_c1" function="crossing" crossingEdges="j30_j40 j40_j30">
        <lane id=":j30_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="307.50,-3.50 307.50,3.50" outlineShape="309.50,-3.50 309.50,3.50 307.91,3.62 306.56,3.99 305.50,4.58 305.50,-3.50"/>
    </edge>
    <edge id=":j30_c2" function="crossing" crossingEdges="j30_j20 j20_j30">
        <lane id=":j30_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="292.50,3.50 292.50,-3.50" outlineShape="290.50,3.50 290.50,-3.50 294.50,-3.50 294.50,4.58 293.44,3.99 292.09,3.62"/>
    </edge>
    <edge id=":j30_w0" function="walkingarea">
        <lane id=":j30_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="290.50,3.50 290.50,6.00 294.00,9.50 296.50,9.50 296.38,7.91 296.01,6.56 295.40,5.46 294.54,4.60 293.44,3.99 292.09,3.62"/>
    </edge>
    <edge id=":j30_w1" function="walkingarea">
        <lane id=":j30_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="303.50,9.50 306.00,9.50 309.50,6.00 309.50,3.50 307.91,3.62 306.56,3.99 305.46,4.60 304.60,5.46 303.99,6.56 303.62,7.91"/>
    </edge>
    <edge id=":j30_w2" function="walkingarea">
        <lane id=":j30_w2_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="305.50,-3.50 309.50,-3.50 309.50,-6.00 290.50,-6.00 290.50,-3.50 294.50,-3.50"/>
    </edge>
    <edge id=":j31_0" function="internal">
        <lane id=":j31_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="298.25,119.50 297.77,116.11 296.31,113.69 294.50,112.60"/>
    </edge>
    <edge id=":j31_1" function="internal">
        <lane id=":j31_1_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="298.25,119.50 298.25,100.50"/>
    </edge>
    <edge id=":j31_2" function="internal">
        <lane id=":j31_2_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="298.25,119.50 298.95,114.58 299.04,114.43"/>
    </edge>
    <edge id=":j31_12" function="internal">
        <lane id=":j31_12_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="294.50,112.60 293.89,112.23 290.50,111.75"/>
    </edge>
    <edge id=":j31_13" function="internal">
        <lane id=":j31_13_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="299.04,114.43 301.06,111.06 304.58,108.95 309.50,108.25"/>
    </edge>
    <edge id=":j31_3" function="internal">
        <lane id=":j31_3_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="309.50,111.75 306.11,112.23 303.69,113.69 302.60,115.50"/>
    </edge>
    <edge id=":j31_4" function="internal">
        <lane id=":j31_4_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="309.50,111.75 290.50,111.75"/>
    </edge>
    <edge id=":j31_5" function="internal">
        <lane id=":j31_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="309.50,111.75 304.58,111.05 304.43,110.96"/>
    </edge>
    <edge id=":j31_14" function="internal">
        <lane id=":j31_14_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="302.60,115.50 302.23,116.11 301.75,119.50"/>
    </edge>
    <edge id=":j31_15" function="internal">
        <lane id=":j31_15_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="304.43,110.96 301.06,108.94 298.95,105.42 298.25,100.50"/>
    </edge>
    <edge id=":j31_6" function="internal">
        <lane id=":j31_6_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="301.75,100.50 302.23,103.89 303.69,106.31 305.50,107.40"/>
    </edge>
    <edge id=":j31_7" function="internal">
        <lane id=":j31_7_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="301.75,100.50 301.75,119.50"/>
    </edge>
    <edge id=":j31_8" function="internal">
        <lane id=":j31_8_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="301.75,100.50 301.05,105.42 300.96,105.57"/>
    </edge>
    <edge id=":j31_16" function="internal">
        <lane id=":j31_16_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="305.50,107.40 306.11,107.77 309.50,108.25"/>
    </edge>
    <edge id=":j31_17" function="internal">
        <lane id=":j31_17_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="300.96,105.57 298.94,108.94 295.42,111.05 290.50,111.75"/>
    </edge>
    <edge id=":j31_9" function="internal">
        <lane id=":j31_9_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="290.50,108.25 293.89,107.77 296.31,106.31 297.40,104.50"/>
    </edge>
    <edge id=":j31_10" function="internal">
        <lane id=":j31_10_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="290.50,108.25 309.50,108.25"/>
    </edge>
    <edge id=":j31_11" function="internal">
        <lane id=":j31_11_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="290.50,108.25 295.42,108.95 295.57,109.04"/>
    </edge>
    <edge id=":j31_18" function="internal">
        <lane id=":j31_18_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="297.40,104.50 297.77,103.89 298.25,100.50"/>
    </edge>
    <edge id=":j31_19" function="internal">
        <lane id=":j31_19_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="295.57,109.04 298.94,111.06 301.05,114.58 301.75,119.50"/>
    </edge>
    <edge id=":j31_c0" function="crossing" crossingEdges="j31_j32 j32_j31">
        <lane id=":j31_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="303.50,117.50 296.50,117.50" outlineShape="303.50,119.50 296.50,119.50 296.38,117.91 296.01,116.56 295.42,115.50 304.58,115.50 303.99,116.56 303.62,117.91"/>
    </edge>
    <edge id=":j31_c1" function="crossing" crossingEdges="j31_j41 j41_j31">
        <lane id=":j31_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="307.50,106.50 307.50,113.50" outlineShape="309.50,106.40 309.50,113.60 307.91,113.62 306.56,113.99 305.50,114.58 305.50,105.42 306.56,106.01 307.91,106.38"/>
    </edge>
    <edge id=":j31_c2" function="crossing" crossingEdges="j31_j30 j30_j31">
        <lane id=":j31_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="296.50,102.50 303.50,102.50" outlineShape="296.50,100.50 303.50,100.50 303.62,102.09 303.99,103.44 304.58,104.50 295.42,104.50 296.01,103.44 296.38,102.09"/>
    </edge>
    <edge id=":j31_c3" function="crossing" crossingEdges="j31_j21 j21_j31">
        <lane id=":j31_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="292.50,113.50 292.50,106.50" outlineShape="290.50,113.60 290.50,106.40 292.09,106.38 293.44,106.01 294.50,105.42 294.50,114.58 293.44,113.99 292.09,113.62"/>
    </edge>
    <edge id=":j31_w0" function="walkingarea">
        <lane id=":j31_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="290.50,113.50 290.50,116.00 294.00,119.50 296.50,119.50 296.38,117.91 296.01,116.56 295.40,115.46 294.54,114.60 293.44,113.99 292.09,113.62"/>
    </edge>
    <edge id=":j31_w1" function="walkingarea">
        <lane id=":j31_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="303.50,119.50 306.00,119.50 309.50,116.00 309.50,113.50 307.91,113.62 306.56,113.99 305.46,114.60 304.60,115.46 303.99,116.56 303.62,117.91"/>
    </edge>
    <edge id=":j31_w2" function="walkingarea">
        <lane id=":j31_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="309.50,106.50 309.50,104.00 306.00,100.50 303.50,100.50 303.62,102.09 303.99,103.44 304.60,104.54 305.46,105.40 306.56,106.01 307.91,106.38"/>
    </edge>
    <edge id=":j31_w3" function="walkingarea">
        <lane id=":j31_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="296.50,100.50 294.00,100.50 290.50,104.00 290.50,106.50 292.09,106.38 293.44,106.01 294.54,105.40 295.40,104.54 296.01,103.44 296.38,102.09"/>
    </edge>
    <edge id=":j32_0" function="internal">
        <lane id=":j32_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="298.25,229.50 297.77,226.11 296.31,223.69 294.50,222.60"/>
    </edge>
    <edge id=":j32_1" function="internal">
        <lane id=":j32_1_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="298.25,229.50 298.25,210.50"/>
    </edge>
    <edge id=":j32_2" function="internal">
        <lane id=":j32_2_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="298.25,229.50 298.95,224.58 299.04,224.43"/>
    </edge>
    <edge id=":j32_12" function="internal">
        <lane id=":j32_12_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="294.50,222.60 293.89,222.23 290.50,221.75"/>
    </edge>
    <edge id=":j32_13" function="internal">
        <lane id=":j32_13_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="299.04,224.43 301.06,221.06 304.58,218.95 309.50,218.25"/>
    </edge>
    <edge id=":j32_3" function="internal">
        <lane id=":j32_3_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="309.50,221.75 306.11,222.23 303.69,223.69 302.60,225.50"/>
    </edge>
    <edge id=":j32_4" function="internal">
        <lane id=":j32_4_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="309.50,221.75 290.50,221.75"/>
    </edge>
    <edge id=":j32_5" function="internal">
        <lane id=":j32_5_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="309.50,221.75 304.58,221.05 304.43,220.96"/>
    </edge>
    <edge id=":j32_14" function="internal">
        <lane id=":j32_14_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="302.60,225.50 302.23,226.11 301.75,229.50"/>
    </edge>
    <edge id=":j32_15" function="internal">
        <lane id=":j32_15_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="304.43,220.96 301.06,218.94 298.95,215.42 298.25,210.50"/>
    </edge>
    <edge id=":j32_6" function="internal">
        <lane id=":j32_6_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="301.75,210.50 302.23,213.89 303.69,216.31 305.50,217.40"/>
    </edge>
    <edge id=":j32_7" function="internal">
        <lane id=":j32_7_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="301.75,210.50 301.75,229.50"/>
    </edge>
    <edge id=":j32_8" function="internal">
        <lane id=":j32_8_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="301.75,210.50 301.05,215.42 300.96,215.57"/>
    </edge>
    <edge id=":j32_16" function="internal">
        <lane id=":j32_16_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="305.50,217.40 306.11,217.77 309.50,218.25"/>
    </edge>
    <edge id=":j32_17" function="internal">
        <lane id=":j32_17_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="300.96,215.57 298.94,218.94 295.42,221.05 290.50,221.75"/>
    </edge>
    <edge id=":j32_9" function="internal">
        <lane id=":j32_9_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="290.50,218.25 293.89,217.77 296.31,216.31 297.40,214.50"/>
    </edge>
    <edge id=":j32_10" function="internal">
        <lane id=":j32_10_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="290.50,218.25 309.50,218.25"/>
    </edge>
    <edge id=":j32_11" function="internal">
        <lane id=":j32_11_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="290.50,218.25 295.42,218.95 295.57,219.04"/>
    </edge>
    <edge id=":j32_18" function="internal">
        <lane id=":j32_18_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="297.40,214.50 297.77,213.89 298.25,210.50"/>
    </edge>
    <edge id=":j32_19" function="internal">
        <lane id=":j32_19_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="295.57,219.04 298.94,221.06 301.05,224.58 301.75,229.50"/>
    </edge>
    <edge id=":j32_c0" function="crossing" crossingEdges="j32_j33 j33_j32">
        <lane id=":j32_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="303.50,227.50 296.50,227.50" outlineShape="303.50,229.50 296.50,229.50 296.38,227.91 296.01,226.56 295.42,225.50 304.58,225.50 303.99,226.56 303.62,227.91"/>
    </edge>
    <edge id=":j32_c1" function="crossing" crossingEdges="j32_j42 j42_j32">
        <lane id=":j32_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="307.50,216.50 307.50,223.50" outlineShape="309.50,216.40 309.50,223.60 307.91,223.62 306.56,223.99 305.50,224.58 305.50,215.42 306.56,216.01 307.91,216.38"/>
    </edge>
    <edge id=":j32_c2" function="crossing" crossingEdges="j32_j31 j31_j32">
        <lane id=":j32_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="296.50,212.50 303.50,212.50" outlineShape="296.50,210.50 303.50,210.50 303.62,212.09 303.99,213.44 304.58,214.50 295.42,214.50 296.01,213.44 296.38,212.09"/>
    </edge>
    <edge id=":j32_c3" function="crossing" crossingEdges="j32_j22 j22_j32">
        <lane id=":j32_c3_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="292.50,223.50 292.50,216.50" outlineShape="290.50,223.60 290.50,216.40 292.09,216.38 293.44,216.01 294.50,215.42 294.50,224.58 293.44,223.99 292.09,223.62"/>
    </edge>
    <edge id=":j32_w0" function="walkingarea">
        <lane id=":j32_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="290.50,223.50 290.50,226.00 294.00,229.50 296.50,229.50 296.38,227.91 296.01,226.56 295.40,225.46 294.54,224.60 293.44,223.99 292.09,223.62"/>
    </edge>
    <edge id=":j32_w1" function="walkingarea">
        <lane id=":j32_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="303.50,229.50 306.00,229.50 309.50,226.00 309.50,223.50 307.91,223.62 306.56,223.99 305.46,224.60 304.60,225.46 303.99,226.56 303.62,227.91"/>
    </edge>
    <edge id=":j32_w2" function="walkingarea">
        <lane id=":j32_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="309.50,216.50 309.50,214.00 306.00,210.50 303.50,210.50 303.62,212.09 303.99,213.44 304.60,214.54 305.46,215.40 306.56,216.01 307.91,216.38"/>
    </edge>
    <edge id=":j32_w3" function="walkingarea">
        <lane id=":j32_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="296.50,210.50 294.00,210.50 290.50,214.00 290.50,216.50 292.09,216.38 293.44,216.01 294.54,215.40 295.40,214.54 296.01,213.44 296.38,212.09"/>
    </edge>
    <edge id=":j33_0" function="internal">
        <lane id=":j33_0_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="309.50,331.75 290.50,331.75"/>
    </edge>
    <edge id=":j33_1" function="internal">
        <lane id=":j33_1_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="309.50,331.75 304.58,331.05 304.43,330.96"/>
    </edge>
    <edge id=":j33_6" function="internal">
        <lane id=":j33_6_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="304.43,330.96 301.06,328.94 298.95,325.42 298.25,320.50"/>
    </edge>
    <edge id=":j33_2" function="internal">
        <lane id=":j33_2_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="301.75,320.50 302.23,323.89 303.69,326.31 305.50,327.40"/>
    </edge>
    <edge id=":j33_3" function="internal">
        <lane id=":j33_3_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" width="3.50" shape="301.75,320.50 301.05,325.42 298.94,328.94 295.42,331.05 294.50,331.18"/>
    </edge>
    <edge id=":j33_7" function="internal">
        <lane id=":j33_7_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="305.50,327.40 306.11,327.77 309.50,328.25"/>
    </edge>
    <edge id=":j33_8" function="internal">
        <lane id=":j33_8_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="294.50,331.18 290.50,331.75"/>
    </edge>
    <edge id=":j33_4" function="internal">
        <lane id=":j33_4_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="290.50,328.25 293.89,327.77 296.31,326.31 297.40,324.50"/>
    </edge>
    <edge id=":j33_5" function="internal">
        <lane id=":j33_5_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="290.50,328.25 309.50,328.25"/>
    </edge>
    <edge id=":j33_9" function="internal">
        <lane id=":j33_9_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="297.40,324.50 297.77,323.89 298.25,320.50"/>
    </edge>
    <edge id=":j33_c0" function="crossing" crossingEdges="j33_j43 j43_j33">
        <lane id=":j33_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="307.50,326.50 307.50,333.50" outlineShape="309.50,326.50 309.50,333.50 305.50,333.50 305.50,325.42 306.56,326.01 307.91,326.38"/>
    </edge>
    <edge id=":j33_c1" function="crossing" crossingEdges="j33_j32 j32_j33">
        <lane id=":j33_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="296.50,322.50 303.50,322.50" outlineShape="296.50,320.50 303.50,320.50 303.62,322.09 303.99,323.44 304.58,324.50 295.42,324.50 296.01,323.44 296.38,322.09"/>
    </edge>
    <edge id=":j33_c2" function="crossing" crossingEdges="j33_j23 j23_j33">
        <lane id=":j33_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="292.50,333.50 292.50,326.50" outlineShape="290.50,333.50 290.50,326.50 292.09,326.38 293.44,326.01 294.50,325.42 294.50,333.50"/>
    </edge>
    <edge id=":j33_w0" function="walkingarea">
        <lane id=":j33_w0_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="294.50,333.50 290.50,333.50 290.50,336.00 309.50,336.00 309.50,333.50 305.50,333.50"/>
    </edge>
    <edge id=":j33_w1" function="walkingarea">
        <lane id=":j33_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="309.50,326.50 309.50,324.00 306.00,320.50 303.50,320.50 303.62,322.09 303.99,323.44 304.60,324.54 305.46,325.40 306.56,326.01 307.91,326.38"/>
    </edge>
    <edge id=":j33_w2" function="walkingarea">
        <lane id=":j33_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="296.50,320.50 294.00,320.50 290.50,324.00 290.50,326.50 292.09,326.38 293.44,326.01 294.54,325.40 295.40,324.54 296.01,323.44 296.38,322.09"/>
    </edge>
    <edge id=":j40_0" function="internal">
        <lane id=":j40_0_0" index="0" disallow="pedestrian" speed="5.80" length="6.85" width="3.50" shape="398.25,6.00 397.98,4.14 397.19,2.81 395.86,2.02 394.00,1.75"/>
    </edge>
    <edge id=":j40_1" function="internal">
        <lane id=":j40_1_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="394.00,-1.75 397.39,-1.27 399.81,0.19 401.27,2.61 401.75,6.00"/>
    </edge>
    <edge id=":j40_c0" function="crossing" crossingEdges="j40_j41 j41_j40">
        <lane id=":j40_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="403.50,4.00 396.50,4.00" outlineShape="403.50,6.00 396.50,6.00 396.45,5.34 396.30,4.78 396.04,4.32 395.68,3.96 395.22,3.70 394.66,3.55 394.38,3.53 396.50,2.00 403.50,2.00 402.90,2.00 403.31,3.48"/>
    </edge>
    <edge id=":j40_w0" function="walkingarea">
        <lane id=":j40_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="394.00,3.50 394.00,6.00 396.50,6.00 396.45,5.34 396.30,4.78 396.04,4.32 395.68,3.96 395.22,3.70 394.66,3.55"/>
    </edge>
    <edge id=":j40_w1" function="walkingarea">
        <lane id=":j40_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.16" width="4.00" shape="403.50,6.00 406.00,6.00 405.76,2.82 405.02,0.12 403.80,-2.08 402.08,-3.80 399.88,-5.02 397.18,-5.76 394.00,-6.00 394.00,-3.50 396.52,-3.31 398.65,-2.72 400.40,-1.76 401.76,-0.40 402.72,1.35 403.31,3.48"/>
    </edge>
    <edge id=":j41_0" function="internal">
        <lane id=":j41_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="398.25,119.50 397.77,116.11 396.31,113.69 394.50,112.60"/>
    </edge>
    <edge id=":j41_1" function="internal">
        <lane id=":j41_1_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="398.25,119.50 398.25,100.50"/>
    </edge>
    <edge id=":j41_6" function="internal">
        <lane id=":j41_6_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="394.50,112.60 393.89,112.23 390.50,111.75"/>
    </edge>
    <edge id=":j41_2" function="internal">
        <lane id=":j41_2_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="401.75,100.50 401.75,119.50"/>
    </edge>
    <edge id=":j41_3" function="internal">
        <lane id=":j41_3_0" index="0" disallow="pedestrian" speed="8.33" length="5.14" width="3.50" shape="401.75,100.50 401.05,105.42 400.96,105.57"/>
    </edge>
    <edge id=":j41_7" function="internal">
        <lane id=":j41_7_0" index="0" disallow="pedestrian" speed="8.33" length="13.00" width="3.50" shape="400.96,105.57 398.94,108.94 395.42,111.05 390.50,111.75"/>
    </edge>
    <edge id=":j41_4" function="internal">
        <lane id=":j41_4_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="390.50,108.25 393.89,107.77 396.31,106.31 397.40,104.50"/>
    </edge>
    <edge id=":j41_5" function="internal">
        <lane id=":j41_5_0" index="0" disallow="pedestrian" speed="8.33" length="14.10" width="3.50" shape="390.50,108.25 395.42,108.95 398.94,111.06 401.05,114.58 401.18,115.50"/>
    </edge>
    <edge id=":j41_8" function="internal">
        <lane id=":j41_8_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="397.40,104.50 397.77,103.89 398.25,100.50"/>
    </edge>
    <edge id=":j41_9" function="internal">
        <lane id=":j41_9_0" index="0" disallow="pedestrian" speed="8.33" length="4.04" width="3.50" shape="401.18,115.50 401.75,119.50"/>
    </edge>
    <edge id=":j41_c0" function="crossing" crossingEdges="j41_j42 j42_j41">
        <lane id=":j41_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="403.50,117.50 396.50,117.50" outlineShape="403.50,119.50 396.50,119.50 396.38,117.91 396.01,116.56 395.42,115.50 403.50,115.50"/>
    </edge>
    <edge id=":j41_c1" function="crossing" crossingEdges="j41_j40 j40_j41">
        <lane id=":j41_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="396.50,102.50 403.50,102.50" outlineShape="396.50,100.50 403.50,100.50 403.50,104.50 395.42,104.50 396.01,103.44 396.38,102.09"/>
    </edge>
    <edge id=":j41_c2" function="crossing" crossingEdges="j41_j31 j31_j41">
        <lane id=":j41_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="392.50,113.50 392.50,106.50" outlineShape="390.50,113.60 390.50,106.40 392.09,106.38 393.44,106.01 394.50,105.42 394.50,114.58 393.44,113.99 392.09,113.62"/>
    </edge>
    <edge id=":j41_w0" function="walkingarea">
        <lane id=":j41_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="390.50,113.50 390.50,116.00 394.00,119.50 396.50,119.50 396.38,117.91 396.01,116.56 395.40,115.46 394.54,114.60 393.44,113.99 392.09,113.62"/>
    </edge>
    <edge id=":j41_w1" function="walkingarea">
        <lane id=":j41_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="403.50,115.50 403.50,119.50 406.00,119.50 406.00,100.50 403.50,100.50 403.50,104.50"/>
    </edge>
    <edge id=":j41_w2" function="walkingarea">
        <lane id=":j41_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="396.50,100.50 394.00,100.50 390.50,104.00 390.50,106.50 392.09,106.38 393.44,106.01 394.54,105.40 395.40,104.54 396.01,103.44 396.38,102.09"/>
    </edge>
    <edge id=":j42_0" function="internal">
        <lane id=":j42_0_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="398.25,229.50 397.77,226.11 396.31,223.69 393.89,222.23 390.50,221.75"/>
    </edge>
    <edge id=":j42_1" function="internal">
        <lane id=":j42_1_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="398.25,229.50 398.25,210.50"/>
    </edge>
    <edge id=":j42_2" function="internal">
        <lane id=":j42_2_0" index="0" disallow="pedestrian" speed="8.33" length="19.00" width="3.50" shape="401.75,210.50 401.75,229.50"/>
    </edge>
    <edge id=":j42_3" function="internal">
        <lane id=":j42_3_0" index="0" disallow="pedestrian" speed="8.33" length="18.14" width="3.50" shape="401.75,210.50 401.05,215.42 398.94,218.94 395.42,221.05 390.50,221.75"/>
    </edge>
    <edge id=":j42_4" function="internal">
        <lane id=":j42_4_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="390.50,218.25 393.89,217.77 396.31,216.31 397.77,213.89 398.25,210.50"/>
    </edge>
    <edge id=":j42_5" function="internal">
        <lane id=":j42_5_0" index="0" disallow="pedestrian" speed="8.33" length="18.14" width="3.50" shape="390.50,218.25 395.42,218.95 398.94,221.06 401.05,224.58 401.75,229.50"/>
    </edge>
    <edge id=":j42_c0" function="crossing" crossingEdges="j42_j43 j43_j42">
        <lane id=":j42_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="403.50,227.50 396.50,227.50" outlineShape="403.50,229.50 396.50,229.50 396.38,227.91 396.01,226.56 395.42,225.50 403.50,225.50"/>
    </edge>
    <edge id=":j42_c1" function="crossing" crossingEdges="j42_j41 j41_j42">
        <lane id=":j42_c1_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="396.50,212.50 403.50,212.50" outlineShape="396.50,210.50 403.50,210.50 403.50,214.50 395.42,214.50 396.01,213.44 396.38,212.09"/>
    </edge>
    <edge id=":j42_c2" function="crossing" crossingEdges="j42_j32 j32_j42">
        <lane id=":j42_c2_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="392.50,223.50 392.50,216.50" outlineShape="390.50,223.60 390.50,216.40 392.09,216.38 393.44,216.01 394.50,215.42 394.50,224.58 393.44,223.99 392.09,223.62"/>
    </edge>
    <edge id=":j42_w0" function="walkingarea">
        <lane id=":j42_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="390.50,223.50 390.50,226.00 394.00,229.50 396.50,229.50 396.38,227.91 396.01,226.56 395.40,225.46 394.54,224.60 393.44,223.99 392.09,223.62"/>
    </edge>
    <edge id=":j42_w1" function="walkingarea">
        <lane id=":j42_w1_0" index="0" allow="pedestrian" speed="2.78" length="12.13" width="4.00" shape="403.50,225.50 403.50,229.50 406.00,229.50 406.00,210.50 403.50,210.50 403.50,214.50"/>
    </edge>
    <edge id=":j42_w2" function="walkingarea">
        <lane id=":j42_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="396.50,210.50 394.00,210.50 390.50,214.00 390.50,216.50 392.09,216.38 393.44,216.01 394.54,215.40 395.40,214.54 396.01,213.44 396.38,212.09"/>
    </edge>
    <edge id=":j43_0" function="internal">
        <lane id=":j43_0_0" index="0" disallow="pedestrian" speed="7.57" length="12.50" width="3.50" shape="401.75,324.00 401.27,327.39 399.81,329.81 397.39,331.27 394.00,331.75"/>
    </edge>
    <edge id=":j43_1" function="internal">
        <lane id=":j43_1_0" index="0" disallow="pedestrian" speed="5.80" length="1.77" width="3.50" shape="394.00,328.25 395.75,328.00"/>
    </edge>
    <edge id=":j43_2" function="internal">
        <lane id=":j43_2_0" index="0" disallow="pedestrian" speed="5.80" length="5.09" width="3.50" shape="395.75,328.00 395.86,327.98 397.19,327.19 397.98,325.86 398.25,324.00"/>
    </edge>
    <edge id=":j43_c0" function="crossing" crossingEdges="j43_j42 j42_j43">
        <lane id=":j43_c0_0" index="0" allow="pedestrian" speed="2.78" length="7.00" width="4.00" shape="396.50,326.00 403.50,326.00" outlineShape="396.50,324.00 403.50,324.00 403.31,326.52 402.90,328.00 403.50,328.00 396.50,328.00 394.38,326.47 394.66,326.45 395.22,326.30 395.68,326.04 396.04,325.68 396.30,325.22 396.45,324.66"/>
    </edge>
    <edge id=":j43_w0" function="walkingarea">
        <lane id=":j43_w0_0" index="0" allow="pedestrian" speed="2.78" length="10.16" width="4.00" shape="394.00,333.50 394.00,336.00 397.18,335.76 399.88,335.02 402.08,333.80 403.80,332.08 405.02,329.88 405.76,327.18 406.00,324.00 403.50,324.00 403.31,326.52 402.72,328.65 401.76,330.40 400.40,331.76 398.65,332.72 396.52,333.31"/>
    </edge>
    <edge id=":j43_w1" function="walkingarea">
        <lane id=":j43_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.25" width="4.00" shape="396.50,324.00 394.00,324.00 394.00,326.50 394.66,326.45 395.22,326.30 395.68,326.04 396.04,325.68 396.30,325.22 396.45,324.66"/>
    </edge>

    <edge id="j00_j01" from="j00" to="j01" priority="2" type="street">
        <lane id="j00_j01_0" index="0" allow="pedestrian" speed="8.33" length="94.50" width="2.50" shape="4.75,6.00 4.75,100.50"/>
        <lane id="j00_j01_1" index="1" disallow="pedestrian" speed="8.33" length="94.50" width="3.50" shape="1.75,6.00 1.75,100.50"/>
    </edge>
    <edge id="j00_j10" from="j00" to="j10" priority="2" type="street">
        <lane id="j00_j10_0" index="0" allow="pedestrian" speed="8.33" length="84.50" width="2.50" shape="6.00,-4.75 90.50,-4.75"/>
        <lane id="j00_j10_1" index="1" disallow="pedestrian" speed="8.33" length="84.50" width="3.50" shape="6.00,-1.75 90.50,-1.75"/>
    </edge>
    <edge id="j01_j00" from="j01" to="j00" priority="2" type="street">
        <lane id="j01_j00_0" index="0" allow="pedestrian" speed="8.33" length="94.50" width="2.50" shape="-4.75,100.50 -4.75,6.00"/>
        <lane id="j01_j00_1" index="1" disallow="pedestrian" speed="8.33" length="94.50" width="3.50" shape="-1.75,100.50 -1.75,6.00"/>
    </edge>
    <edge id="j01_j02" from="j01" to="j02" priority="2" type="street">
        <lane id="j01_j02_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="4.75,119.50 4.75,210.50"/>
        <lane id="j01_j02_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="1.75,119.50 1.75,210.50"/>
    </edge>
    <edge id="j01_j11" from="j01" to="j11" priority="2" type="street">
        <lane id="j01_j11_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="9.50,105.25 90.50,105.25"/>
        <lane id="j01_j11_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="9.50,108.25 90.50,108.25"/>
    </edge>
    <edge id="j02_j01" from="j02" to="j01" priority="2" type="street">
        <lane id="j02_j01_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="-4.75,210.50 -4.75,119.50"/>
        <lane id="j02_j01_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="-1.75,210.50 -1.75,119.50"/>
    </edge>
    <edge id="j02_j03" from="j02" to="j03" priority="2" type="street">
        <lane id="j02_j03_0" index="0" allow="pedestrian" speed="8.33" length="94.50" width="2.50" shape="4.75,229.50 4.75,324.00"/>
        <lane id="j02_j03_1" index="1" disallow="pedestrian" speed="8.33" length="94.50" width="3.50" shape="1.75,229.50 1.75,324.00"/>
    </edge>
    <edge id="j02_j12" from="j02" to="j12" priority="2" type="street">
        <lane id="j02_j12_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="9.50,215.25 90.50,215.25"/>
        <lane id="j02_j12_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="9.50,218.25 90.50,218.25"/>
    </edge>
    <edge id="j03_j02" from="j03" to="j02" priority="2" type="street">
        <lane id="j03_j02_0" index="0" allow="pedestrian" speed="8.33" length="94.50" width="2.50" shape="-4.75,324.00 -4.75,229.50"/>
        <lane id="j03_j02_1" index="1" disallow="pedestrian" speed="8.33" length="94.50" width="3.50" shape="-1.75,324.00 -1.75,229.50"/>
    </edge>
    <edge id="j03_j13" from="j03" to="j13" priority="2" type="street">
        <lane id="j03_j13_0" index="0" allow="pedestrian" speed="8.33" length="84.50" width="2.50" shape="6.00,325.25 90.50,325.25"/>
        <lane id="j03_j13_1" index="1" disallow="pedestrian" speed="8.33" length="84.50" width="3.50" shape="6.00,328.25 90.50,328.25"/>
    </edge>
    <edge id="j10_j00" from="j10" to="j00" priority="2" type="street">
        <lane id="j10_j00_0" index="0" allow="pedestrian" speed="8.33" length="84.50" width="2.50" shape="90.50,4.75 6.00,4.75"/>
        <lane id="j10_j00_1" index="1" disallow="pedestrian" speed="8.33" length="84.50" width="3.50" shape="90.50,1.75 6.00,1.75"/>
    </edge>
    <edge id="j10_j11" from="j10" to="j11" priority="2" type="street">
        <lane id="j10_j11_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="104.75,9.50 104.75,100.50"/>
        <lane id="j10_j11_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="101.75,9.50 101.75,100.50"/>
    </edge>
    <edge id="j10_j20" from="j10" to="j20" priority="2" type="street">
        <lane id="j10_j20_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="109.50,-4.75 190.50,-4.75"/>
        <lane id="j10_j20_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="109.50,-1.75 190.50,-1.75"/>
    </edge>
    <edge id="j11_j01" from="j11" to="j01" priority="2" type="street">
        <lane id="j11_j01_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="90.50,114.75 9.50,114.75"/>
        <lane id="j11_j01_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="90.50,111.75 9.50,111.75"/>
    </edge>
    <edge id="j11_j10" from="j11" to="j10" priority="2" type="street">
        <lane id="j11_j10_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="95.25,100.50 95.25,9.50"/>
        <lane id="j11_j10_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="98.25,100.50 98.25,9.50"/>
    </edge>
    <edge id="j11_j12" from="j11" to="j12" priority="2" type="street">
        <lane id="j11_j12_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="104.75,119.50 104.75,210.50"/>
        <lane id="j11_j12_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="101.75,119.50 101.75,210.50"/>
    </edge>
    <edge id="j11_j21" from="j11" to="j21" priority="2" type="street">
        <lane id="j11_j21_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="109.50,105.25 190.50,105.25"/>
        <lane id="j11_j21_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="109.50,108.25 190.50,108.25"/>
    </edge>
    <edge id="j12_j02" from="j12" to="j02" priority="2" type="street">
        <lane id="j12_j02_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="90.50,224.75 9.50,224.75"/>
        <lane id="j12_j02_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="90.50,221.75 9.50,221.75"/>
    </edge>
    <edge id="j12_j11" from="j12" to="j11" priority="2" type="street">
        <lane id="j12_j11_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="95.25,210.50 95.25,119.50"/>
        <lane id="j12_j11_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="98.25,210.50 98.25,119.50"/>
    </edge>
    <edge id="j12_j13" from="j12" to="j13" priority="2" type="street">
        <lane id="j12_j13_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="104.75,229.50 104.75,320.50"/>
        <lane id="j12_j13_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="101.75,229.50 101.75,320.50"/>
    </edge>
    <edge id="j12_j22" from="j12" to="j22" priority="2" type="street">
        <lane id="j12_j22_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="109.50,215.25 190.50,215.25"/>
        <lane id="j12_j22_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="109.50,218.25 190.50,218.25"/>
    </edge>
    <edge id="j13_j03" from="j13" to="j03" priority="2" type="street">
        <lane id="j13_j03_0" index="0" allow="pedestrian" speed="8.33" length="84.50" width="2.50" shape="90.50,334.75 6.00,334.75"/>
        <lane id="j13_j03_1" index="1" disallow="pedestrian" speed="8.33" length="84.50" width="3.50" shape="90.50,331.75 6.00,331.75"/>
    </edge>
    <edge id="j13_j12" from="j13" to="j12" priority="2" type="street">
        <lane id="j13_j12_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="95.25,320.50 95.25,229.50"/>
        <lane id="j13_j12_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="98.25,320.50 98.25,229.50"/>
    </edge>
    <edge id="j13_j23" from="j13" to="j23" priority="2" type="street">
        <lane id="j13_j23_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="109.50,325.25 190.50,325.25"/>
        <lane id="j13_j23_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="109.50,328.25 190.50,328.25"/>
    </edge>
    <edge id="j20_j10" from="j20" to="j10" priority="2" type="street">
        <lane id="j20_j10_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="190.50,4.75 109.50,4.75"/>
        <lane id="j20_j10_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="190.50,1.75 109.50,1.75"/>
    </edge>
    <edge id="j20_j21" from="j20" to="j21" priority="2" type="street">
        <lane id="j20_j21_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="204.75,9.50 204.75,100.50"/>
        <lane id="j20_j21_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="201.75,9.50 201.75,100.50"/>
    </edge>
    <edge id="j20_j30" from="j20" to="j30" priority="2" type="street">
        <lane id="j20_j30_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="209.50,-4.75 290.50,-4.75"/>
        <lane id="j20_j30_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="209.50,-1.75 290.50,-1.75"/>
    </edge>
    <edge id="j21_j11" from="j21" to="j11" priority="2" type="street">
        <lane id="j21_j11_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="190.50,114.75 109.50,114.75"/>
        <lane id="j21_j11_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="190.50,111.75 109.50,111.75"/>
    </edge>
    <edge id="j21_j20" from="j21" to="j20" priority="2" type="street">
        <lane id="j21_j20_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="195.25,100.50 195.25,9.50"/>
        <lane id="j21_j20_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="198.25,100.50 198.25,9.50"/>
    </edge>
    <edge id="j21_j31" from="j21" to="j31" priority="2" type="street">
        <lane id="j21_j31_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="209.50,105.25 290.50,105.25"/>
        <lane id="j21_j31_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="209.50,108.25 290.50,108.25"/>
    </edge>
    <edge id="j22_j12" from="j22" to="j12" priority="2" type="street">
        <lane id="j22_j12_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="190.50,224.75 109.50,224.75"/>
        <lane id="j22_j12_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="190.50,221.75 109.50,221.75"/>
    </edge>
    <edge id="j22_j23" from="j22" to="j23" priority="2" type="street">
        <lane id="j22_j23_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="204.75,229.50 204.75,320.50"/>
        <lane id="j22_j23_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="201.75,229.50 201.75,320.50"/>
    </edge>
    <edge id="j22_j32" from="j22" to="j32" priority="2" type="street">
        <lane id="j22_j32_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="209.50,215.25 290.50,215.25"/>
        <lane id="j22_j32_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="209.50,218.25 290.50,218.25"/>
    </edge>
    <edge id="j23_j13" from="j23" to="j13" priority="2" type="street">
        <lane id="j23_j13_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="190.50,334.75 109.50,334.75"/>
        <lane id="j23_j13_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="190.50,331.75 109.50,331.75"/>
    </edge>
    <edge id="j23_j22" from="j23" to="j22" priority="2" type="street">
        <lane id="j23_j22_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="195.25,320.50 195.25,229.50"/>
        <lane id="j23_j22_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="198.25,320.50 198.25,229.50"/>
    </edge>
    <edge id="j23_j33" from="j23" to="j33" priority="2" type="street">
        <lane id="j23_j33_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="209.50,325.25 290.50,325.25"/>
        <lane id="j23_j33_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="209.50,328.25 290.50,328.25"/>
    </edge>
    <edge id="j30_j20" from="j30" to="j20" priority="2" type="street">
        <lane id="j30_j20_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="290.50,4.75 209.50,4.75"/>
        <lane id="j30_j20_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="290.50,1.75 209.50,1.75"/>
    </edge>
    <edge id="j30_j31" from="j30" to="j31" priority="2" type="street">
        <lane id="j30_j31_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="304.75,9.50 304.75,100.50"/>
        <lane id="j30_j31_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="301.75,9.50 301.75,100.50"/>
    </edge>
    <edge id="j30_j40" from="j30" to="j40" priority="2" type="street">
        <lane id="j30_j40_0" index="0" allow="pedestrian" speed="8.33" length="84.50" width="2.50" shape="309.50,-4.75 394.00,-4.75"/>
        <lane id="j30_j40_1" index="1" disallow="pedestrian" speed="8.33" length="84.50" width="3.50" shape="309.50,-1.75 394.00,-1.75"/>
    </edge>
    <edge id="j31_j21" from="j31" to="j21" priority="2" type="street">
        <lane id="j31_j21_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="290.50,114.75 209.50,114.75"/>
        <lane id="j31_j21_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="290.50,111.75 209.50,111.75"/>
    </edge>
    <edge id="j31_j30" from="j31" to="j30" priority="2" type="street">
        <lane id="j31_j30_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="295.25,100.50 295.25,9.50"/>
        <lane id="j31_j30_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="298.25,100.50 298.25,9.50"/>
    </edge>
    <edge id="j31_j32" from="j31" to="j32" priority="2" type="street">
        <lane id="j31_j32_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="304.75,119.50 304.75,210.50"/>
        <lane id="j31_j32_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="301.75,119.50 301.75,210.50"/>
    </edge>
    <edge id="j31_j41" from="j31" to="j41" priority="2" type="street">
        <lane id="j31_j41_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="309.50,105.25 390.50,105.25"/>
        <lane id="j31_j41_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="309.50,108.25 390.50,108.25"/>
    </edge>
    <edge id="j32_j22" from="j32" to="j22" priority="2" type="street">
        <lane id="j32_j22_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="290.50,224.75 209.50,224.75"/>
        <lane id="j32_j22_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="290.50,221.75 209.50,221.75"/>
    </edge>
    <edge id="j32_j31" from="j32" to="j31" priority="2" type="street">
        <lane id="j32_j31_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="295.25,210.50 295.25,119.50"/>
        <lane id="j32_j31_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="298.25,210.50 298.25,119.50"/>
    </edge>
    <edge id="j32_j33" from="j32" to="j33" priority="2" type="street">
        <lane id="j32_j33_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="304.75,229.50 304.75,320.50"/>
        <lane id="j32_j33_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="301.75,229.50 301.75,320.50"/>
    </edge>
    <edge id="j32_j42" from="j32" to="j42" priority="2" type="street">
        <lane id="j32_j42_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="309.50,215.25 390.50,215.25"/>
        <lane id="j32_j42_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="309.50,218.25 390.50,218.25"/>
    </edge>
    <edge id="j33_j23" from="j33" to="j23" priority="2" type="street">
        <lane id="j33_j23_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="290.50,334.75 209.50,334.75"/>
        <lane id="j33_j23_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="290.50,331.75 209.50,331.75"/>
    </edge>
    <edge id="j33_j32" from="j33" to="j32" priority="2" type="street">
        <lane id="j33_j32_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="295.25,320.50 295.25,229.50"/>
        <lane id="j33_j32_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="298.25,320.50 298.25,229.50"/>
    </edge>
    <edge id="j33_j43" from="j33" to="j43" priority="2" type="street">
        <lane id="j33_j43_0" index="0" allow="pedestrian" speed="8.33" length="84.50" width="2.50" shape="309.50,325.25 394.00,325.25"/>
        <lane id="j33_j43_1" index="1" disallow="pedestrian" speed="8.33" length="84.50" width="3.50" shape="309.50,328.25 394.00,328.25"/>
    </edge>
    <edge id="j40_j30" from="j40" to="j30" priority="2" type="street">
        <lane id="j40_j30_0" index="0" allow="pedestrian" speed="8.33" length="84.50" width="2.50" shape="394.00,4.75 309.50,4.75"/>
        <lane id="j40_j30_1" index="1" disallow="pedestrian" speed="8.33" length="84.50" width="3.50" shape="394.00,1.75 309.50,1.75"/>
    </edge>
    <edge id="j40_j41" from="j40" to="j41" priority="2" type="street">
        <lane id="j40_j41_0" index="0" allow="pedestrian" speed="8.33" length="94.50" width="2.50" shape="404.75,6.00 404.75,100.50"/>
        <lane id="j40_j41_1" index="1" disallow="pedestrian" speed="8.33" length="94.50" width="3.50" shape="401.75,6.00 401.75,100.50"/>
    </edge>
    <edge id="j41_j31" from="j41" to="j31" priority="2" type="street">
        <lane id="j41_j31_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="390.50,114.75 309.50,114.75"/>
        <lane id="j41_j31_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="390.50,111.75 309.50,111.75"/>
    </edge>
    <edge id="j41_j40" from="j41" to="j40" priority="2" type="street">
        <lane id="j41_j40_0" index="0" allow="pedestrian" speed="8.33" length="94.50" width="2.50" shape="395.25,100.50 395.25,6.00"/>
        <lane id="j41_j40_1" index="1" disallow="pedestrian" speed="8.33" length="94.50" width="3.50" shape="398.25,100.50 398.25,6.00"/>
    </edge>
    <edge id="j41_j42" from="j41" to="j42" priority="2" type="street">
        <lane id="j41_j42_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="404.75,119.50 404.75,210.50"/>
        <lane id="j41_j42_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="401.75,119.50 401.75,210.50"/>
    </edge>
    <edge id="j42_j32" from="j42" to="j32" priority="2" type="street">
        <lane id="j42_j32_0" index="0" allow="pedestrian" speed="8.33" length="81.00" width="2.50" shape="390.50,224.75 309.50,224.75"/>
        <lane id="j42_j32_1" index="1" disallow="pedestrian" speed="8.33" length="81.00" width="3.50" shape="390.50,221.75 309.50,221.75"/>
    </edge>
    <edge id="j42_j41" from="j42" to="j41" priority="2" type="street">
        <lane id="j42_j41_0" index="0" allow="pedestrian" speed="8.33" length="91.00" width="2.50" shape="395.25,210.50 395.25,119.50"/>
        <lane id="j42_j41_1" index="1" disallow="pedestrian" speed="8.33" length="91.00" width="3.50" shape="398.25,210.50 398.25,119.50"/>
    </edge>
    <edge id="j42_j43" from="j42" to="j43" priority="2" type="street">
        <lane id="j42_j43_0" index="0" allow="pedestrian" speed="8.33" length="94.50" width="2.50" shape="404.75,229.50 404.75,324.00"/>
        <lane id="j42_j43_1" index="1" disallow="pedestrian" speed="8.33" length="94.50" width="3.50" shape="401.75,229.50 401.75,324.00"/>
    </edge>
    <edge id="j43_j33" from="j43" to="j33" priority="2" type="street">
        <lane id="j43_j33_0" index="0" allow="pedestrian" speed="8.33" length="84.50" width="2.50" shape="394.00,334.75 309.50,334.75"/>
        <lane id="j43_j33_1" index="1" disallow="pedestrian" speed="8.33" length="84.50" width="3.50" shape="394.00,331.75 309.50,331.75"/>
    </edge>
    <edge id="j43_j42" from="j43" to="j42" priority="2" type="street">
        <lane id="j43_j42_0" index="0" allow="pedestrian" speed="8.33" length="94.50" width="2.50" shape="395.25,324.00 395.25,229.50"/>
        <lane id="j43_j42_1" index="1" disallow="pedestrian" speed="8.33" length="94.50" width="3.50" shape="398.25,324.00 398.25,229.50"/>
    </edge>

    <tlLogic id="j02" type="static" programID="0" offset="0">
        <phase duration="22" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="22" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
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
        <phase duration="22" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="22" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="j13" type="static" programID="0" offset="0">
        <phase duration="22" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="22" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="j21" type="static" programID="0" offset="0">
        <phase duration="22" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="22" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="j22" type="static" programID="0" offset="0">
        <phase duration="22" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="22" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j30" type="static" programID="0" offset="0">
        <phase duration="22" state="rrgGGgGrr"/>
        <phase duration="5"  state="rrgGGgrrr"/>
        <phase duration="3"  state="rryyyyrrr"/>
        <phase duration="22" state="ggrrrrrGG"/>
        <phase duration="5"  state="ggrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j31" type="static" programID="0" offset="0">
        <phase duration="22" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="22" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="j32" type="static" programID="0" offset="0">
        <phase duration="22" state="gGgrrrgGgrrrrGrG"/>
        <phase duration="5"  state="gGgrrrgGgrrrrrrr"/>
        <phase duration="3"  state="yyyrrryyyrrrrrrr"/>
        <phase duration="22" state="rrrgGgrrrgGgGrGr"/>
        <phase duration="5"  state="rrrgGgrrrgGgrrrr"/>
        <phase duration="3"  state="rrryyyrrryyyrrrr"/>
    </tlLogic>
    <tlLogic id="j33" type="static" programID="0" offset="0">
        <phase duration="22" state="GgrrgGrGr"/>
        <phase duration="5"  state="GgrrgGrrr"/>
        <phase duration="3"  state="yyrryyrrr"/>
        <phase duration="22" state="rrggrrGrG"/>
        <phase duration="5"  state="rrggrrrrr"/>
        <phase duration="3"  state="rryyrrrrr"/>
    </tlLogic>
    <tlLogic id="j41" type="static" programID="0" offset="0">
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
    <junction id="j01" type="allway_stop" x="0.00" y="110.00" incLanes="j02_j01_0 j02_j01_1 j11_j01_0 j11_j01_1 j00_j01_0 j00_j01_1 :j01_w1_0 :j01_w2_0 :j01_w0_0" intLanes=":j01_0_0 :j01_1_0 :j01_2_0 :j01_3_0 :j01_4_0 :j01_5_0 :j01_c0_0 :j01_c1_0 :j01_c2_0" shape="-6.00,119.50 6.00,119.50 6.29,117.79 6.64,117.14 7.14,116.64 7.79,116.29 8.57,116.07 9.50,116.00 9.50,104.00 7.79,103.71 7.14,103.36 6.64,102.86 6.29,102.21 6.07,101.43 6.00,100.50 -6.00,100.50" radius="3.50">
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
    <junction id="j02" type="traffic_light" x="0.00" y="220.00" incLanes="j03_j02_0 j03_j02_1 j12_j02_0 j12_j02_1 j01_j02_0 j01_j02_1 :j02_w1_0 :j02_w2_0 :j02_w0_0" intLanes=":j02_0_0 :j02_6_0 :j02_7_0 :j02_8_0 :j02_9_0 :j02_5_0 :j02_c0_0 :j02_c1_0 :j02_c2_0" shape="-6.00,229.50 6.00,229.50 6.29,227.79 6.64,227.14 7.14,226.64 7.79,226.29 8.57,226.07 9.50,226.00 9.50,214.00 7.79,213.71 7.14,213.36 6.64,212.86 6.29,212.21 6.07,211.43 6.00,210.50 -6.00,210.50" radius="3.50">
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
    <junction id="j03" type="priority" x="0.00" y="330.00" incLanes="j13_j03_0 j13_j03_1 j02_j03_0 j02_j03_1 :j03_w1_0" intLanes=":j03_0_0 :j03_2_0 :j03_c0_0" shape="6.00,336.00 6.00,324.00 -6.00,324.00 -5.76,327.18 -5.02,329.88 -3.80,332.08 -2.08,333.80 0.12,335.02 2.82,335.76" radius="3.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="j10" type="traffic_light" x="100.00" y="0.00" incLanes="j11_j10_0 j11_j10_1 j20_j10_0 j20_j10_1 j00_j10_0 j00_j10_1 :j10_w1_0 :j10_w2_0 :j10_w0_0" intLanes=":j10_6_0 :j10_7_0 :j10_8_0 :j10_3_0 :j10_4_0 :j10_9_0 :j10_c0_0 :j10_c1_0 :j10_c2_0" shape="94.00,9.50 106.00,9.50 106.29,7.79 106.64,7.14 107.14,6.64 107.79,6.29 108.57,6.07 109.50,6.00 109.50,-6.00 90.50,-6.00 90.50,6.00 92.21,6.29 92.86,6.64 93.36,7.14 93.71,7.79 93.93,8.57" radius="3.50">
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
    <junction id="j11" type="traffic_light" x="100.00" y="110.00" incLanes="j12_j11_0 j12_j11_1 j21_j11_0 j21_j11_1 j10_j11_0 j10_j11_1 j01_j11_0 j01_j11_1 :j11_w1_0 :j11_w2_0 :j11_w3_0 :j11_w0_0" intLanes=":j11_12_0 :j11_1_0 :j11_13_0 :j11_14_0 :j11_4_0 :j11_15_0 :j11_16_0 :j11_7_0 :j11_17_0 :j11_18_0 :j11_10_0 :j11_19_0 :j11_c0_0 :j11_c1_0 :j11_c2_0 :j11_c3_0" shape="94.00,119.50 106.00,119.50 106.29,117.79 106.64,117.14 107.14,116.64 107.79,116.29 108.57,116.07 109.50,116.00 109.50,104.00 107.79,103.71 107.14,103.36 106.64,102.86 106.29,102.21 106.07,101.43 106.00,100.50 94.00,100.50 93.71,102.21 93.36,102.86 92.86,103.36 92.21,103.71 91.43,103.93 90.50,104.00 90.50,116.00 92.21,116.29 92.86,116.64 93.36,117.14 93.71,117.79 93.93,118.57" radius="3.50">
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
    <junction id="j12" type="traffic_light" x="100.00" y="220.00" incLanes="j13_j12_0 j13_j12_1 j22_j12_0 j22_j12_1 j11_j12_0 j11_j12_1 j02_j12_0 j02_j12_1 :j12_w1_0 :j12_w2_0 :j12_w3_0 :j12_w0_0" intLanes=":j12_12_0 :j12_1_0 :j12_13_0 :j12_14_0 :j12_4_0 :j12_15_0 :j12_16_0 :j12_7_0 :j12_17_0 :j12_18_0 :j12_10_0 :j12_19_0 :j12_c0_0 :j12_c1_0 :j12_c2_0 :j12_c3_0" shape="94.00,229.50 106.00,229.50 106.29,227.79 106.64,227.14 107.14,226.64 107.79,226.29 108.57,226.07 109.50,226.00 109.50,214.00 107.79,213.71 107.14,213.36 106.64,212.86 106.29,212.21 106.07,211.43 106.00,210.50 94.00,210.50 93.71,212.21 93.36,212.86 92.86,213.36 92.21,213.71 91.43,213.93 90.50,214.00 90.50,226.00 92.21,226.29 92.86,226.64 93.36,227.14 93.71,227.79 93.93,228.57" radius="3.50">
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
    <junction id="j13" type="traffic_light" x="100.00" y="330.00" incLanes="j23_j13_0 j23_j13_1 j12_j13_0 j12_j13_1 j03_j13_0 j03_j13_1 :j13_w1_0 :j13_w2_0 :j13_w0_0" intLanes=":j13_0_0 :j13_6_0 :j13_7_0 :j13_8_0 :j13_9_0 :j13_5_0 :j13_c0_0 :j13_c1_0 :j13_c2_0" shape="109.50,336.00 109.50,324.00 107.79,323.71 107.14,323.36 106.64,322.86 106.29,322.21 106.07,321.43 106.00,320.50 94.00,320.50 93.71,322.21 93.36,322.86 92.86,323.36 92.21,323.71 91.43,323.93 90.50,324.00 90.50,336.00" radius="3.50">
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
    <junction id="j20" type="priority" x="200.00" y="0.00" incLanes="j21_j20_0 j21_j20_1 j30_j20_0 j30_j20_1 j10_j20_0 j10_j20_1 :j20_w1_0 :j20_w2_0 :j20_w0_0" intLanes=":j20_0_0 :j20_1_0 :j20_6_0 :j20_3_0 :j20_4_0 :j20_7_0 :j20_c0_0 :j20_c1_0 :j20_c2_0" shape="194.00,9.50 206.00,9.50 206.29,7.79 206.64,7.14 207.14,6.64 207.79,6.29 208.57,6.07 209.50,6.00 209.50,-6.00 190.50,-6.00 190.50,6.00 192.21,6.29 192.86,6.64 193.36,7.14 193.71,7.79 193.93,8.57" radius="3.50">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="010111000" foes="011111000" cont="0"/>
        <request index="2" response="001000000" foes="011100000" cont="1"/>
        <request index="3" response="000000000" foes="110100011" cont="0"/>
        <request index="4" response="000000000" foes="110000010" cont="0"/>
        <request index="5" response="001001100" foes="101001110" cont="1"/>
        <request index="6" response="000000011" foes="000100111" cont="0"/>
        <request index="7" response="000011100" foes="000011110" cont="0"/>
        <request index="8" response="000111000" foes="000111001" cont="0"/>
    </junction>
    <junction id="j21" type="traffic_light" x="200.00" y="110.00" incLanes="j31_j21_0 j31_j21_1 j20_j21_0 j20_j21_1 j11_j21_0 j11_j21_1 :j21_w1_0 :j21_w2_0 :j21_w0_0" intLanes=":j21_0_0 :j21_6_0 :j21_7_0 :j21_8_0 :j21_9_0 :j21_5_0 :j21_c0_0 :j21_c1_0 :j21_c2_0" shape="209.50,116.00 209.50,104.00 207.79,103.71 207.14,103.36 206.64,102.86 206.29,102.21 206.07,101.43 206.00,100.50 194.00,100.50 193.71,102.21 193.36,102.86 192.86,103.36 192.21,103.71 191.43,103.93 190.50,104.00 190.50,116.00" radius="3.50">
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
    <junction id="j22" type="traffic_light" x="200.00" y="220.00" incLanes="j23_j22_0 j23_j22_1 j32_j22_0 j32_j22_1 j12_j22_0 j12_j22_1 :j22_w1_0 :j22_w2_0 :j22_w0_0" intLanes=":j22_6_0 :j22_7_0 :j22_8_0 :j22_3_0 :j22_4_0 :j22_9_0 :j22_c0_0 :j22_c1_0 :j22_c2_0" shape="194.00,229.50 206.00,229.50 206.29,227.79 206.64,227.14 207.14,226.64 207.79,226.29 208.57,226.07 209.50,226.00 209.50,214.00 190.50,214.00 190.50,226.00 192.21,226.29 192.86,226.64 193.36,227.14 193.71,227.79 193.93,228.57" radius="3.50">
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
    <junction id="j23" type="priority" x="200.00" y="330.00" incLanes="j33_j23_0 j33_j23_1 j22_j23_0 j22_j23_1 j13_j23_0 j13_j23_1 :j23_w1_0 :j23_w2_0 :j23_w0_0" intLanes=":j23_0_0 :j23_6_0 :j23_2_0 :j23_3_0 :j23_7_0 :j23_5_0 :j23_c0_0 :j23_c1_0 :j23_c2_0" shape="209.50,336.00 209.50,324.00 207.79,323.71 207.14,323.36 206.64,322.86 206.29,322.21 206.07,321.43 206.00,320.50 194.00,320.50 193.71,322.21 193.36,322.86 192.86,323.36 192.21,323.71 191.43,323.93 190.50,324.00 190.50,336.00" radius="3.50">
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
    <junction id="j30" type="traffic_light" x="300.00" y="0.00" incLanes="j31_j30_0 j31_j30_1 j40_j30_0 j40_j30_1 j20_j30_0 j20_j30_1 :j30_w1_0 :j30_w2_0 :j30_w0_0" intLanes=":j30_6_0 :j30_7_0 :j30_8_0 :j30_3_0 :j30_4_0 :j30_9_0 :j30_c0_0 :j30_c1_0 :j30_c2_0" shape="294.00,9.50 306.00,9.50 306.29,7.79 306.64,7.14 307.14,6.64 307.79,6.29 308.57,6.07 309.50,6.00 309.50,-6.00 290.50,-6.00 290.50,6.00 292.21,6.29 292.86,6.64 293.36,7.14 293.71,7.79 293.93,8.57" radius="3.50">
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
    <junction id="j31" type="traffic_light" x="300.00" y="110.00" incLanes="j32_j31_0 j32_j31_1 j41_j31_0 j41_j31_1 j30_j31_0 j30_j31_1 j21_j31_0 j21_j31_1 :j31_w1_0 :j31_w2_0 :j31_w3_0 :j31_w0_0" intLanes=":j31_12_0 :j31_1_0 :j31_13_0 :j31_14_0 :j31_4_0 :j31_15_0 :j31_16_0 :j31_7_0 :j31_17_0 :j31_18_0 :j31_10_0 :j31_19_0 :j31_c0_0 :j31_c1_0 :j31_c2_0 :j31_c3_0" shape="294.00,119.50 306.00,119.50 306.29,117.79 306.64,117.14 307.14,116.64 307.79,116.29 308.57,116.07 309.50,116.00 309.50,104.00 307.79,103.71 307.14,103.36 306.64,102.86 306.29,102.21 306.07,101.43 306.00,100.50 294.00,100.50 293.71,102.21 293.36,102.86 292.86,103.36 292.21,103.71 291.43,103.93 290.50,104.00 290.50,116.00 292.21,116.29 292.86,116.64 293.36,117.14 293.71,117.79 293.93,118.57" radius="3.50">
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
    <junction id="j32" type="traffic_light" x="300.00" y="220.00" incLanes="j33_j32_0 j33_j32_1 j42_j32_0 j42_j32_1 j31_j32_0 j31_j32_1 j22_j32_0 j22_j32_1 :j32_w1_0 :j32_w2_0 :j32_w3_0 :j32_w0_0" intLanes=":j32_12_0 :j32_1_0 :j32_13_0 :j32_14_0 :j32_4_0 :j32_15_0 :j32_16_0 :j32_7_0 :j32_17_0 :j32_18_0 :j32_10_0 :j32_19_0 :j32_c0_0 :j32_c1_0 :j32_c2_0 :j32_c3_0" shape="294.00,229.50 306.00,229.50 306.29,227.79 306.64,227.14 307.14,226.64 307.79,226.29 308.57,226.07 309.50,226.00 309.50,214.00 307.79,213.71 307.14,213.36 306.64,212.86 306.29,212.21 306.07,211.43 306.00,210.50 294.00,210.50 293.71,212.21 293.36,212.86 292.86,213.36 292.21,213.71 291.43,213.93 290.50,214.00 290.50,226.00 292.21,226.29 292.86,226.64 293.36,227.14 293.71,227.79 293.93,228.57" radius="3.50">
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
    <junction id="j33" type="traffic_light" x="300.00" y="330.00" incLanes="j43_j33_0 j43_j33_1 j32_j33_0 j32_j33_1 j23_j33_0 j23_j33_1 :j33_w1_0 :j33_w2_0 :j33_w0_0" intLanes=":j33_0_0 :j33_6_0 :j33_7_0 :j33_8_0 :j33_9_0 :j33_5_0 :j33_c0_0 :j33_c1_0 :j33_c2_0" shape="309.50,336.00 309.50,324.00 307.79,323.71 307.14,323.36 306.64,322.86 306.29,322.21 306.07,321.43 306.00,320.50 294.00,320.50 293.71,322.21 293.36,322.86 292.86,323.36 292.21,323.71 291.43,323.93 290.50,324.00 290.50,336.00" radius="3.50">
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
    <junction id="j40" type="priority" x="400.00" y="0.00" incLanes="j41_j40_0 j41_j40_1 j30_j40_0 j30_j40_1 :j40_w1_0" intLanes=":j40_0_0 :j40_1_0 :j40_c0_0" shape="394.00,6.00 406.00,6.00 405.76,2.82 405.02,0.12 403.80,-2.08 402.08,-3.80 399.88,-5.02 397.18,-5.76 394.00,-6.00" radius="3.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="j41" type="traffic_light" x="400.00" y="110.00" incLanes="j42_j41_0 j42_j41_1 j40_j41_0 j40_j41_1 j31_j41_0 j31_j41_1 :j41_w1_0 :j41_w2_0 :j41_w0_0" intLanes=":j41_6_0 :j41_1_0 :j41_2_0 :j41_7_0 :j41_8_0 :j41_9_0 :j41_c0_0 :j41_c1_0 :j41_c2_0" shape="394.00,119.50 406.00,119.50 406.00,100.50 394.00,100.50 393.71,102.21 393.36,102.86 392.86,103.36 392.21,103.71 391.43,103.93 390.50,104.00 390.50,116.00 392.21,116.29 392.86,116.64 393.36,117.14 393.71,117.79 393.93,118.57" radius="3.50">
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
    <junction id="j42" type="allway_stop" x="400.00" y="220.00" incLanes="j43_j42_0 j43_j42_1 j41_j42_0 j41_j42_1 j32_j42_0 j32_j42_1 :j42_w1_0 :j42_w2_0 :j42_w0_0" intLanes=":j42_0_0 :j42_1_0 :j42_2_0 :j42_3_0 :j42_4_0 :j42_5_0 :j42_c0_0 :j42_c1_0 :j42_c2_0" shape="394.00,229.50 406.00,229.50 406.00,210.50 394.00,210.50 393.71,212.21 393.36,212.86 392.86,213.36 392.21,213.71 391.43,213.93 390.50,214.00 390.50,226.00 392.21,226.29 392.86,226.64 393.36,227.14 393.71,227.79 393.93,228.57" radius="3.50">
        <request index="0" response="100001000" foes="101001000" cont="0"/>
        <request index="1" response="000111000" foes="011111000" cont="0"/>
        <request index="2" response="000100000" foes="011100000" cont="0"/>
        <request index="3" response="100100011" foes="110100011" cont="0"/>
        <request index="4" response="010000010" foes="110000010" cont="0"/>
        <request index="5" response="001001110" foes="101001110" cont="0"/>
        <request index="6" response="000000111" foes="000100111" cont="0"/>
        <request index="7" response="000001110" foes="000011110" cont="0"/>
        <request index="8" response="000110000" foes="000111001" cont="0"/>
    </junction>
    <junction id="j43" type="priority" x="400.00" y="330.00" incLanes="j42_j43_0 j42_j43_1 j33_j43_0 j33_j43_1 :j43_w1_0" intLanes=":j43_0_0 :j43_2_0 :j43_c0_0" shape="406.00,324.00 394.00,324.00 394.00,336.00 397.18,335.76 399.88,335.02 402.08,333.80 403.80,332.08 405.02,329.88 405.76,327.18" radius="3.50">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":j00_2_0" type="internal" x="4.25" y="2.00" incLanes=":j00_1_0" intLanes=":j00_c0_0"/>
    <junction id=":j02_6_0" type="internal" x="-0.96" y="224.43" incLanes=":j02_1_0 j01_j02_1" intLanes=":j02_3_0 :j02_4_0 :j02_5_0 :j02_c0_0 :j02_c1_0"/>
    <junction id=":j02_7_0" type="internal" x="2.60" y="225.50" incLanes=":j02_2_0" intLanes=":j02_5_0 :j02_c0_0 :j02_c1_0"/>
    <junction id=":j02_8_0" type="internal" x="-1.18" y="214.50" incLanes=":j02_3_0" intLanes=":j02_0_0 :j02_1_0 :j02_5_0 :j02_c1_0 :j02_c2_0"/>
    <junction id=":j02_9_0" type="internal" x="5.50" y="217.40" incLanes=":j02_4_0" intLanes=":j02_1_0 :j02_c1_0 :j02_c2_0"/>
    <junction id=":j03_2_0" type="internal" x="2.00" y="325.75" incLanes=":j03_1_0" intLanes=":j03_c0_0"/>
    <junction id=":j10_6_0" type="internal" x="94.50" y="2.60" incLanes=":j10_0_0" intLanes=":j10_3_0 :j10_c0_0 :j10_c2_0"/>
    <junction id=":j10_7_0" type="internal" x="105.50" y="-1.18" incLanes=":j10_1_0" intLanes=":j10_3_0 :j10_4_0 :j10_5_0 :j10_c0_0 :j10_c1_0"/>
    <junction id=":j10_8_0" type="internal" x="102.60" y="5.50" incLanes=":j10_2_0" intLanes=":j10_5_0 :j10_c0_0 :j10_c1_0"/>
    <junction id=":j10_9_0" type="internal" x="95.57" y="-0.96" incLanes=":j10_5_0 j20_j10_1" intLanes=":j10_1_0 :j10_2_0 :j10_3_0 :j10_c0_0 :j10_c2_0"/>
    <junction id=":j11_12_0" type="internal" x="94.50" y="112.60" incLanes=":j11_0_0" intLanes=":j11_4_0 :j11_8_0 :j11_c0_0 :j11_c3_0"/>
    <junction id=":j11_13_0" type="internal" x="99.04" y="114.43" incLanes=":j11_2_0 j10_j11_1" intLanes=":j11_4_0 :j11_5_0 :j11_6_0 :j11_7_0 :j11_10_0 :j11_11_0 :j11_c0_0 :j11_c1_0"/>
    <junction id=":j11_14_0" type="internal" x="102.60" y="115.50" incLanes=":j11_3_0" intLanes=":j11_7_0 :j11_11_0 :j11_c0_0 :j11_c1_0"/>
    <junction id=":j11_15_0" type="internal" x="104.43" y="110.96" incLanes=":j11_5_0 j01_j11_1" intLanes=":j11_1_0 :j11_2_0 :j11_7_0 :j11_8_0 :j11_9_0 :j11_10_0 :j11_c1_0 :j11_c2_0"/>
    <junction id=":j11_16_0" type="internal" x="105.50" y="107.40" incLanes=":j11_6_0" intLanes=":j11_2_0 :j11_10_0 :j11_c1_0 :j11_c2_0"/>
    <junction id=":j11_17_0" type="internal" x="100.96" y="105.57" incLanes=":j11_8_0 j12_j11_1" intLanes=":j11_0_0 :j11_1_0 :j11_4_0 :j11_5_0 :j11_10_0 :j11_11_0 :j11_c2_0 :j11_c3_0"/>
    <junction id=":j11_18_0" type="internal" x="97.40" y="104.50" incLanes=":j11_9_0" intLanes=":j11_1_0 :j11_5_0 :j11_c2_0 :j11_c3_0"/>
    <junction id=":j11_19_0" type="internal" x="95.57" y="109.04" incLanes=":j11_11_0 j21_j11_1" intLanes=":j11_1_0 :j11_2_0 :j11_3_0 :j11_4_0 :j11_7_0 :j11_8_0 :j11_c0_0 :j11_c3_0"/>
    <junction id=":j12_12_0" type="internal" x="94.50" y="222.60" incLanes=":j12_0_0" intLanes=":j12_4_0 :j12_8_0 :j12_c0_0 :j12_c3_0"/>
    <junction id=":j12_13_0" type="internal" x="99.04" y="224.43" incLanes=":j12_2_0 j11_j12_1" intLanes=":j12_4_0 :j12_5_0 :j12_6_0 :j12_7_0 :j12_10_0 :j12_11_0 :j12_c0_0 :j12_c1_0"/>
    <junction id=":j12_14_0" type="internal" x="102.60" y="225.50" incLanes=":j12_3_0" intLanes=":j12_7_0 :j12_11_0 :j12_c0_0 :j12_c1_0"/>
    <junction id=":j12_15_0" type="internal" x="104.43" y="220.96" incLanes=":j12_5_0 j02_j12_1" intLanes=":j12_1_0 :j12_2_0 :j12_7_0 :j12_8_0 :j12_9_0 :j12_10_0 :j12_c1_0 :j12_c2_0"/>
    <junction id=":j12_16_0" type="internal" x="105.50" y="217.40" incLanes=":j12_6_0" intLanes=":j12_2_0 :j12_10_0 :j12_c1_0 :j12_c2_0"/>
    <junction id=":j12_17_0" type="internal" x="100.96" y="215.57" incLanes=":j12_8_0 j13_j12_1" intLanes=":j12_0_0 :j12_1_0 :j12_4_0 :j12_5_0 :j12_10_0 :j12_11_0 :j12_c2_0 :j12_c3_0"/>
    <junction id=":j12_18_0" type="internal" x="97.40" y="214.50" incLanes=":j12_9_0" intLanes=":j12_1_0 :j12_5_0 :j12_c2_0 :j12_c3_0"/>
    <junction id=":j12_19_0" type="internal" x="95.57" y="219.04" incLanes=":j12_11_0 j22_j12_1" intLanes=":j12_1_0 :j12_2_0 :j12_3_0 :j12_4_0 :j12_7_0 :j12_8_0 :j12_c0_0 :j12_c3_0"/>
    <junction id=":j13_6_0" type="internal" x="104.43" y="330.96" incLanes=":j13_1_0 j03_j13_1" intLanes=":j13_3_0 :j13_4_0 :j13_5_0 :j13_c0_0 :j13_c1_0"/>
    <junction id=":j13_7_0" type="internal" x="105.50" y="327.40" incLanes=":j13_2_0" intLanes=":j13_5_0 :j13_c0_0 :j13_c1_0"/>
    <junction id=":j13_8_0" type="internal" x="94.50" y="331.18" incLanes=":j13_3_0" intLanes=":j13_0_0 :j13_1_0 :j13_5_0 :j13_c1_0 :j13_c2_0"/>
    <junction id=":j13_9_0" type="internal" x="97.40" y="324.50" incLanes=":j13_4_0" intLanes=":j13_1_0 :j13_c1_0 :j13_c2_0"/>
    <junction id=":j20_6_0" type="internal" x="202.60" y="5.50" incLanes=":j20_2_0" intLanes=":j20_5_0 :j20_c0_0 :j20_c1_0"/>
    <junction id=":j20_7_0" type="internal" x="195.57" y="-0.96" incLanes=":j20_5_0 j30_j20_1" intLanes=":j20_1_0 :j20_2_0 :j20_3_0 :j20_c0_0 :j20_c2_0"/>
    <junction id=":j21_6_0" type="internal" x="204.43" y="110.96" incLanes=":j21_1_0 j11_j21_1" intLanes=":j21_3_0 :j21_4_0 :j21_5_0 :j21_c0_0 :j21_c1_0"/>
    <junction id=":j21_7_0" type="internal" x="205.50" y="107.40" incLanes=":j21_2_0" intLanes=":j21_5_0 :j21_c0_0 :j21_c1_0"/>
    <junction id=":j21_8_0" type="internal" x="194.50" y="111.18" incLanes=":j21_3_0" intLanes=":j21_0_0 :j21_1_0 :j21_5_0 :j21_c1_0 :j21_c2_0"/>
    <junction id=":j21_9_0" type="internal" x="197.40" y="104.50" incLanes=":j21_4_0" intLanes=":j21_1_0 :j21_c1_0 :j21_c2_0"/>
    <junction id=":j22_6_0" type="internal" x="194.50" y="222.60" incLanes=":j22_0_0" intLanes=":j22_3_0 :j22_c0_0 :j22_c2_0"/>
    <junction id=":j22_7_0" type="internal" x="205.50" y="218.82" incLanes=":j22_1_0" intLanes=":j22_3_0 :j22_4_0 :j22_5_0 :j22_c0_0 :j22_c1_0"/>
    <junction id=":j22_8_0" type="internal" x="202.60" y="225.50" incLanes=":j22_2_0" intLanes=":j22_5_0 :j22_c0_0 :j22_c1_0"/>
    <junction id=":j22_9_0" type="internal" x="195.57" y="219.04" incLanes=":j22_5_0 j32_j22_1" intLanes=":j22_1_0 :j22_2_0 :j22_3_0 :j22_c0_0 :j22_c2_0"/>
    <junction id=":j23_6_0" type="internal" x="204.43" y="330.96" incLanes=":j23_1_0 j13_j23_1" intLanes=":j23_3_0 :j23_4_0 :j23_5_0 :j23_c0_0 :j23_c1_0"/>
    <junction id=":j23_7_0" type="internal" x="197.40" y="324.50" incLanes=":j23_4_0" intLanes=":j23_1_0 :j23_c1_0 :j23_c2_0"/>
    <junction id=":j30_6_0" type="internal" x="294.50" y="2.60" incLanes=":j30_0_0" intLanes=":j30_3_0 :j30_c0_0 :j30_c2_0"/>
    <junction id=":j30_7_0" type="internal" x="305.50" y="-1.18" incLanes=":j30_1_0" intLanes=":j30_3_0 :j30_4_0 :j30_5_0 :j30_c0_0 :j30_c1_0"/>
    <junction id=":j30_8_0" type="internal" x="302.60" y="5.50" incLanes=":j30_2_0" intLanes=":j30_5_0 :j30_c0_0 :j30_c1_0"/>
    <junction id=":j30_9_0" type="internal" x="295.57" y="-0.96" incLanes=":j30_5_0 j40_j30_1" intLanes=":j30_1_0 :j30_2_0 :j30_3_0 :j30_c0_0 :j30_c2_0"/>
    <junction id=":j31_12_0" type="internal" x="294.50" y="112.60" incLanes=":j31_0_0" intLanes=":j31_4_0 :j31_8_0 :j31_c0_0 :j31_c3_0"/>
    <junction id=":j31_13_0" type="internal" x="299.04" y="114.43" incLanes=":j31_2_0 j30_j31_1" intLanes=":j31_4_0 :j31_5_0 :j31_6_0 :j31_7_0 :j31_10_0 :j31_11_0 :j31_c0_0 :j31_c1_0"/>
    <junction id=":j31_14_0" type="internal" x="302.60" y="115.50" incLanes=":j31_3_0" intLanes=":j31_7_0 :j31_11_0 :j31_c0_0 :j31_c1_0"/>
    <junction id=":j31_15_0" type="internal" x="304.43" y="110.96" incLanes=":j31_5_0 j21_j31_1" intLanes=":j31_1_0 :j31_2_0 :j31_7_0 :j31_8_0 :j31_9_0 :j31_10_0 :j31_c1_0 :j31_c2_0"/>
    <junction id=":j31_16_0" type="internal" x="305.50" y="107.40" incLanes=":j31_6_0" intLanes=":j31_2_0 :j31_10_0 :j31_c1_0 :j31_c2_0"/>
    <junction id=":j31_17_0" type="internal" x="300.96" y="105.57" incLanes=":j31_8_0 j32_j31_1" intLanes=":j31_0_0 :j31_1_0 :j31_4_0 :j31_5_0 :j31_10_0 :j31_11_0 :j31_c2_0 :j31_c3_0"/>
    <junction id=":j31_18_0" type="internal" x="297.40" y="104.50" incLanes=":j31_9_0" intLanes=":j31_1_0 :j31_5_0 :j31_c2_0 :j31_c3_0"/>
    <junction id=":j31_19_0" type="internal" x="295.57" y="109.04" incLanes=":j31_11_0 j41_j31_1" intLanes=":j31_1_0 :j31_2_0 :j31_3_0 :j31_4_0 :j31_7_0 :j31_8_0 :j31_c0_0 :j31_c3_0"/>
    <junction id=":j32_12_0" type="internal" x="294.50" y="222.60" incLanes=":j32_0_0" intLanes=":j32_4_0 :j32_8_0 :j32_c0_0 :j32_c3_0"/>
    <junction id=":j32_13_0" type="internal" x="299.04" y="224.43" incLanes=":j32_2_0 j31_j32_1" intLanes=":j32_4_0 :j32_5_0 :j32_6_0 :j32_7_0 :j32_10_0 :j32_11_0 :j32_c0_0 :j32_c1_0"/>
    <junction id=":j32_14_0" type="internal" x="302.60" y="225.50" incLanes=":j32_3_0" intLanes=":j32_7_0 :j32_11_0 :j32_c0_0 :j32_c1_0"/>
    <junction id=":j32_15_0" type="internal" x="304.43" y="220.96" incLanes=":j32_5_0 j22_j32_1" intLanes=":j32_1_0 :j32_2_0 :j32_7_0 :j32_8_0 :j32_9_0 :j32_10_0 :j32_c1_0 :j32_c2_0"/>
    <junction id=":j32_16_0" type="internal" x="305.50" y="217.40" incLanes=":j32_6_0" intLanes=":j32_2_0 :j32_10_0 :j32_c1_0 :j32_c2_0"/>
    <junction id=":j32_17_0" type="internal" x="300.96" y="215.57" incLanes=":j32_8_0 j33_j32_1" intLanes=":j32_0_0 :j32_1_0 :j32_4_0 :j32_5_0 :j32_10_0 :j32_11_0 :j32_c2_0 :j32_c3_0"/>
    <junction id=":j32_18_0" type="internal" x="297.40" y="214.50" incLanes=":j32_9_0" intLanes=":j32_1_0 :j32_5_0 :j32_c2_0 :j32_c3_0"/>
    <junction id=":j32_19_0" type="internal" x="295.57" y="219.04" incLanes=":j32_11_0 j42_j32_1" intLanes=":j32_1_0 :j32_2_0 :j32_3_0 :j32_4_0 :j32_7_0 :j32_8_0 :j32_c0_0 :j32_c3_0"/>
    <junction id=":j33_6_0" type="internal" x="304.43" y="330.96" incLanes=":j33_1_0 j23_j33_1" intLanes=":j33_3_0 :j33_4_0 :j33_5_0 :j33_c0_0 :j33_c1_0"/>
    <junction id=":j33_7_0" type="internal" x="305.50" y="327.40" incLanes=":j33_2_0" intLanes=":j33_5_0 :j33_c0_0 :j33_c1_0"/>
    <junction id=":j33_8_0" type="internal" x="294.50" y="331.18" incLanes=":j33_3_0" intLanes=":j33_0_0 :j33_1_0 :j33_5_0 :j33_c1_0 :j33_c2_0"/>
    <junction id=":j33_9_0" type="internal" x="297.40" y="324.50" incLanes=":j33_4_0" intLanes=":j33_1_0 :j33_c1_0 :j33_c2_0"/>
    <junction id=":j41_6_0" type="internal" x="394.50" y="112.60" incLanes=":j41_0_0" intLanes=":j41_3_0 :j41_c0_0 :j41_c2_0"/>
    <junction id=":j41_7_0" type="internal" x="400.96" y="105.57" incLanes=":j41_3_0 j42_j41_1" intLanes=":j41_0_0 :j41_1_0 :j41_5_0 :j41_c1_0 :j41_c2_0"/>
    <junction id=":j41_8_0" type="internal" x="397.40" y="104.50" incLanes=":j41_4_0" intLanes=":j41_1_0 :j41_c1_0 :j41_c2_0"/>
    <junction id=":j41_9_0" type="internal" x="401.18" y="115.50" incLanes=":j41_5_0" intLanes=":j41_1_0 :j41_2_0 :j41_3_0 :j41_c0_0 :j41_c2_0"/>
    <junction id=":j43_2_0" type="internal" x="395.75" y="328.00" incLanes=":j43_1_0" intLanes=":j43_c0_0"/>

    <connection from="j00_j01" to="j01_j11" fromLane="1" toLane="1" via=":j01_4_0" dir="r" state="w"/>
    <connection from="j00_j01" to="j01_j02" fromLane="1" toLane="1" via=":j01_5_0" dir="s" state="w"/>
    <connection from="j00_j10" to="j10_j20" fromLane="1" toLane="1" via=":j10_4_0" tl="j10" linkIndex="4" dir="s" state="o"/>
    <connection from="j00_j10" to="j10_j11" fromLane="1" toLane="1" via=":j10_5_0" tl="j10" linkIndex="5" dir="l" state="o"/>
    <connection from="j01_j00" to="j00_j10" fromLane="1" toLane="1" via=":j00_0_0" dir="l" state="M"/>
    <connection from="j01_j02" to="j02_j12" fromLane="1" toLane="1" via=":j02_4_0" tl="j02" linkIndex="4" dir="r" state="o"/>
    <connection from="j01_j02" to="j02_j03" fromLane="1" toLane="1" via=":j02_5_0" tl="j02" linkIndex="5" dir="s" state="o"/>
    <connection from="j01_j11" to="j11_j10" fromLane="1" toLane="1" via=":j11_9_0" tl="j11" linkIndex="9" dir="r" state="o"/>
    <connection from="j01_j11" to="j11_j21" fromLane="1" toLane="1" via=":j11_10_0" tl="j11" linkIndex="10" dir="s" state="o"/>
    <connection from="j01_j11" to="j11_j12" fromLane="1" toLane="1" via=":j11_11_0" tl="j11" linkIndex="11" dir="l" state="o"/>
    <connection from="j02_j01" to="j01_j00" fromLane="1" toLane="1" via=":j01_0_0" dir="s" state="w"/>
    <connection from="j02_j01" to="j01_j11" fromLane="1" toLane="1" via=":j01_1_0" dir="l" state="w"/>
    <connection from="j02_j03" to="j03_j13" fromLane="1" toLane="1" via=":j03_1_0" dir="r" state="m"/>
    <connection from="j02_j12" to="j12_j11" fromLane="1" toLane="1" via=":j12_9_0" tl="j12" linkIndex="9" dir="r" state="o"/>
    <connection from="j02_j12" to="j12_j22" fromLane="1" toLane="1" via=":j12_10_0" tl="j12" linkIndex="10" dir="s" state="o"/>
    <connection from="j02_j12" to="j12_j13" fromLane="1" toLane="1" via=":j12_11_0" tl="j12" linkIndex="11" dir="l" state="o"/>
    <connection from="j03_j02" to="j02_j01" fromLane="1" toLane="1" via=":j02_0_0" tl="j02" linkIndex="0" dir="s" state="o"/>
    <connection from="j03_j02" to="j02_j12" fromLane="1" toLane="1" via=":j02_1_0" tl="j02" linkIndex="1" dir="l" state="o"/>
    <connection from="j03_j13" to="j13_j12" fromLane="1" toLane="1" via=":j13_4_0" tl="j13" linkIndex="4" dir="r" state="o"/>
    <connection from="j03_j13" to="j13_j23" fromLane="1" toLane="1" via=":j13_5_0" tl="j13" linkIndex="5" dir="s" state="o"/>
    <connection from="j10_j00" to="j00_j01" fromLane="1" toLane="1" via=":j00_1_0" dir="r" state="m"/>
    <connection from="j10_j11" to="j11_j21" fromLane="1" toLane="1" via=":j11_6_0" tl="j11" linkIndex="6" dir="r" state="o"/>
    <connection from="j10_j11" to="j11_j12" fromLane="1" toLane="1" via=":j11_7_0" tl="j11" linkIndex="7" dir="s" state="o"/>
    <connection from="j10_j11" to="j11_j01" fromLane="1" toLane="1" via=":j11_8_0" tl="j11" linkIndex="8" dir="l" state="o"/>
    <connection from="j10_j20" to="j20_j30" fromLane="1" toLane="1" via=":j20_4_0" dir="s" state="M"/>
    <connection from="j10_j20" to="j20_j21" fromLane="1" toLane="1" via=":j20_5_0" dir="l" state="m"/>
    <connection from="j11_j01" to="j01_j02" fromLane="1" toLane="1" via=":j01_2_0" dir="r" state="w"/>
    <connection from="j11_j01" to="j01_j00" fromLane="1" toLane="1" via=":j01_3_0" dir="l" state="w"/>
    <connection from="j11_j10" to="j10_j00" fromLane="1" toLane="1" via=":j10_0_0" tl="j10" linkIndex="0" dir="r" state="o"/>
    <connection from="j11_j10" to="j10_j20" fromLane="1" toLane="1" via=":j10_1_0" tl="j10" linkIndex="1" dir="l" state="o"/>
    <connection from="j11_j12" to="j12_j22" fromLane="1" toLane="1" via=":j12_6_0" tl="j12" linkIndex="6" dir="r" state="o"/>
    <connection from="j11_j12" to="j12_j13" fromLane="1" toLane="1" via=":j12_7_0" tl="j12" linkIndex="7" dir="s" state="o"/>
    <connection from="j11_j12" to="j12_j02" fromLane="1" toLane="1" via=":j12_8_0" tl="j12" linkIndex="8" dir="l" state="o"/>
    <connection from="j11_j21" to="j21_j20" fromLane="1" toLane="1" via=":j21_4_0" tl="j21" linkIndex="4" dir="r" state="o"/>
    <connection from="j11_j21" to="j21_j31" fromLane="1" toLane="1" via=":j21_5_0" tl="j21" linkIndex="5" dir="s" state="o"/>
    <connection from="j12_j02" to="j02_j03" fromLane="1" toLane="1" via=":j02_2_0" tl="j02" linkIndex="2" dir="r" state="o"/>
    <connection from="j12_j02" to="j02_j01" fromLane="1" toLane="1" via=":j02_3_0" tl="j02" linkIndex="3" dir="l" state="o"/>
    <connection from="j12_j11" to="j11_j01" fromLane="1" toLane="1" via=":j11_0_0" tl="j11" linkIndex="0" dir="r" state="o"/>
    <connection from="j12_j11" to="j11_j10" fromLane="1" toLane="1" via=":j11_1_0" tl="j11" linkIndex="1" dir="s" state="o"/>
    <connection from="j12_j11" to="j11_j21" fromLane="1" toLane="1" via=":j11_2_0" tl="j11" linkIndex="2" dir="l" state="o"/>
    <connection from="j12_j13" to="j13_j23" fromLane="1" toLane="1" via=":j13_2_0" tl="j13" linkIndex="2" dir="r" state="o"/>
    <connection from="j12_j13" to="j13_j03" fromLane="1" toLane="1" via=":j13_3_0" tl="j13" linkIndex="3" dir="l" state="o"/>
    <connection from="j12_j22" to="j22_j32" fromLane="1" toLane="1" via=":j22_4_0" tl="j22" linkIndex="4" dir="s" state="o"/>
    <connection from="j12_j22" to="j22_j23" fromLane="1" toLane="1" via=":j22_5_0" tl="j22" linkIndex="5" dir="l" state="o"/>
    <connection from="j13_j03" to="j03_j02" fromLane="1" toLane="1" via=":j03_0_0" dir="l" state="M"/>
    <connection from="j13_j12" to="j12_j02" fromLane="1" toLane="1" via=":j12_0_0" tl="j12" linkIndex="0" dir="r" state="o"/>
    <connection from="j13_j12" to="j12_j11" fromLane="1" toLane="1" via=":j12_1_0" tl="j12" linkIndex="1" dir="s" state="o"/>
    <connection from="j13_j12" to="j12_j22" fromLane="1" toLane="1" via=":j12_2_0" tl="j12" linkIndex="2" dir="l" state="o"/>
    <connection from="j13_j23" to="j23_j22" fromLane="1" toLane="1" via=":j23_4_0" dir="r" state="m"/>
    <connection from="j13_j23" to="j23_j33" fromLane="1" toLane="1" via=":j23_5_0" dir="s" state="M"/>
    <connection from="j20_j10" to="j10_j11" fromLane="1" toLane="1" via=":j10_2_0" tl="j10" linkIndex="2" dir="r" state="o"/>
    <connection from="j20_j10" to="j10_j00" fromLane="1" toLane="1" via=":j10_3_0" tl="j10" linkIndex="3" dir="s" state="o"/>
    <connection from="j20_j21" to="j21_j31" fromLane="1" toLane="1" via=":j21_2_0" tl="j21" linkIndex="2" dir="r" state="o"/>
    <connection from="j20_j21" to="j21_j11" fromLane="1" toLane="1" via=":j21_3_0" tl="j21" linkIndex="3" dir="l" state="o"/>
    <connection from="j20_j30" to="j30_j40" fromLane="1" toLane="1" via=":j30_4_0" tl="j30" linkIndex="4" dir="s" state="o"/>
    <connection from="j20_j30" to="j30_j31" fromLane="1" toLane="1" via=":j30_5_0" tl="j30" linkIndex="5" dir="l" state="o"/>
    <connection from="j21_j11" to="j11_j12" fromLane="1" toLane="1" via=":j11_3_0" tl="j11" linkIndex="3" dir="r" state="o"/>
    <connection from="j21_j11" to="j11_j01" fromLane="1" toLane="1" via=":j11_4_0" tl="j11" linkIndex="4" dir="s" state="o"/>
    <connection from="j21_j11" to="j11_j10" fromLane="1" toLane="1" via=":j11_5_0" tl="j11" linkIndex="5" dir="l" state="o"/>
    <connection from="j21_j20" to="j20_j10" fromLane="1" toLane="1" via=":j20_0_0" dir="r" state="m"/>
    <connection from="j21_j20" to="j20_j30" fromLane="1" toLane="1" via=":j20_1_0" dir="l" state="m"/>
    <connection from="j21_j31" to="j31_j30" fromLane="1" toLane="1" via=":j31_9_0" tl="j31" linkIndex="9" dir="r" state="o"/>
    <connection from="j21_j31" to="j31_j41" fromLane="1" toLane="1" via=":j31_10_0" tl="j31" linkIndex="10" dir="s" state="o"/>
    <connection from="j21_j31" to="j31_j32" fromLane="1" toLane="1" via=":j31_11_0" tl="j31" linkIndex="11" dir="l" state="o"/>
    <connection from="j22_j12" to="j12_j13" fromLane="1" toLane="1" via=":j12_3_0" tl="j12" linkIndex="3" dir="r" state="o"/>
    <connection from="j22_j12" to="j12_j02" fromLane="1" toLane="1" via=":j12_4_0" tl="j12" linkIndex="4" dir="s" state="o"/>
    <connection from="j22_j12" to="j12_j11" fromLane="1" toLane="1" via=":j12_5_0" tl="j12" linkIndex="5" dir="l" state="o"/>
    <connection from="j22_j23" to="j23_j33" fromLane="1" toLane="1" via=":j23_2_0" dir="r" state="m"/>
    <connection from="j22_j23" to="j23_j13" fromLane="1" toLane="1" via=":j23_3_0" dir="l" state="m"/>
    <connection from="j22_j32" to="j32_j31" fromLane="1" toLane="1" via=":j32_9_0" tl="j32" linkIndex="9" dir="r" state="o"/>
    <connection from="j22_j32" to="j32_j42" fromLane="1" toLane="1" via=":j32_10_0" tl="j32" linkIndex="10" dir="s" state="o"/>
    <connection from="j22_j32" to="j32_j33" fromLane="1" toLane="1" via=":j32_11_0" tl="j32" linkIndex="11" dir="l" state="o"/>
    <connection from="j23_j13" to="j13_j03" fromLane="1" toLane="1" via=":j13_0_0" tl="j13" linkIndex="0" dir="s" state="o"/>
    <connection from="j23_j13" to="j13_j12" fromLane="1" toLane="1" via=":j13_1_0" tl="j13" linkIndex="1" dir="l" state="o"/>
    <connection from="j23_j22" to="j22_j12" fromLane="1" toLane="1" via=":j22_0_0" tl="j22" linkIndex="0" dir="r" state="o"/>
    <connection from="j23_j22" to="j22_j32" fromLane="1" toLane="1" via=":j22_1_0" tl="j22" linkIndex="1" dir="l" state="o"/>
    <connection from="j23_j33" to="j33_j32" fromLane="1" toLane="1" via=":j33_4_0" tl="j33" linkIndex="4" dir="r" state="o"/>
    <connection from="j23_j33" to="j33_j43" fromLane="1" toLane="1" via=":j33_5_0" tl="j33" linkIndex="5" dir="s" state="o"/>
    <connection from="j30_j20" to="j20_j21" fromLane="1" toLane="1" via=":j20_2_0" dir="r" state="m"/>
    <connection from="j30_j20" to="j20_j10" fromLane="1" toLane="1" via=":j20_3_0" dir="s" state="M"/>
    <connection from="j30_j31" to="j31_j41" fromLane="1" toLane="1" via=":j31_6_0" tl="j31" linkIndex="6" dir="r" state="o"/>
    <connection from="j30_j31" to="j31_j32" fromLane="1" toLane="1" via=":j31_7_0" tl="j31" linkIndex="7" dir="s" state="o"/>
    <connection from="j30_j31" to="j31_j21" fromLane="1" toLane="1" via=":j31_8_0" tl="j31" linkIndex="8" dir="l" state="o"/>
    <connection from="j30_j40" to="j40_j41" fromLane="1" toLane="1" via=":j40_1_0" dir="l" state="m"/>
    <connection from="j31_j21" to="j21_j11" fromLane="1" toLane="1" via=":j21_0_0" tl="j21" linkIndex="0" dir="s" state="o"/>
    <connection from="j31_j21" to="j21_j20" fromLane="1" toLane="1" via=":j21_1_0" tl="j21" linkIndex="1" dir="l" state="o"/>
    <connection from="j31_j30" to="j30_j20" fromLane="1" toLane="1" via=":j30_0_0" tl="j30" linkIndex="0" dir="r" state="o"/>
    <connection from="j31_j30" to="j30_j40" fromLane="1" toLane="1" via=":j30_1_0" tl="j30" linkIndex="1" dir="l" state="o"/>
    <connection from="j31_j32" to="j32_j42" fromLane="1" toLane="1" via=":j32_6_0" tl="j32" linkIndex="6" dir="r" state="o"/>
    <connection from="j31_j32" to="j32_j33" fromLane="1" toLane="1" via=":j32_7_0" tl="j32" linkIndex="7" dir="s" state="o"/>
    <connection from="j31_j32" to="j32_j22" fromLane="1" toLane="1" via=":j32_8_0" tl="j32" linkIndex="8" dir="l" state="o"/>
    <connection from="j31_j41" to="j41_j40" fromLane="1" toLane="1" via=":j41_4_0" tl="j41" linkIndex="4" dir="r" state="o"/>
    <connection from="j31_j41" to="j41_j42" fromLane="1" toLane="1" via=":j41_5_0" tl="j41" linkIndex="5" dir="l" state="o"/>
    <connection from="j32_j22" to="j22_j23" fromLane="1" toLane="1" via=":j22_2_0" tl="j22" linkIndex="2" dir="r" state="o"/>
    <connection from="j32_j22" to="j22_j12" fromLane="1" toLane="1" via=":j22_3_0" tl="j22" linkIndex="3" dir="s" state="o"/>
    <connection from="j32_j31" to="j31_j21" fromLane="1" toLane="1" via=":j31_0_0" tl="j31" linkIndex="0" dir="r" state="o"/>
    <connection from="j32_j31" to="j31_j30" fromLane="1" toLane="1" via=":j31_1_0" tl="j31" linkIndex="1" dir="s" state="o"/>
    <connection from="j32_j31" to="j31_j41" fromLane="1" toLane="1" via=":j31_2_0" tl="j31" linkIndex="2" dir="l" state="o"/>
    <connection from="j32_j33" to="j33_j43" fromLane="1" toLane="1" via=":j33_2_0" tl="j33" linkIndex="2" dir="r" state="o"/>
    <connection from="j32_j33" to="j33_j23" fromLane="1" toLane="1" via=":j33_3_0" tl="j33" linkIndex="3" dir="l" state="o"/>
    <connection from="j32_j42" to="j42_j41" fromLane="1" toLane="1" via=":j42_4_0" dir="r" state="w"/>
    <connection from="j32_j42" to="j42_j43" fromLane="1" toLane="1" via=":j42_5_0" dir="l" state="w"/>
    <connection from="j33_j23" to="j23_j13" fromLane="1" toLane="1" via=":j23_0_0" dir="s" state="M"/>
    <connection from="j33_j23" to="j23_j22" fromLane="1" toLane="1" via=":j23_1_0" dir="l" state="m"/>
    <connection from="j33_j32" to="j32_j22" fromLane="1" toLane="1" via=":j32_0_0" tl="j32" linkIndex="0" dir="r" state="o"/>
    <connection from="j33_j32" to="j32_j31" fromLane="1" toLane="1" via=":j32_1_0" tl="j32" linkIndex="1" dir="s" state="o"/>
    <connection from="j33_j32" to="j32_j42" fromLane="1" toLane="1" via=":j32_2_0" tl="j32" linkIndex="2" dir="l" state="o"/>
    <connection from="j33_j43" to="j43_j42" fromLane="1" toLane="1" via=":j43_1_0" dir="r" state="m"/>
    <connection from="j40_j30" to="j30_j31" fromLane="1" toLane="1" via=":j30_2_0" tl="j30" linkIndex="2" dir="r" state="o"/>
    <connection from="j40_j30" to="j30_j20" fromLane="1" toLane="1" via=":j30_3_0" tl="j30" linkIndex="3" dir="s" state="o"/>
    <connection from="j40_j41" to="j41_j42" fromLane="1" toLane="1" via=":j41_2_0" tl="j41" linkIndex="2" dir="s" state="o"/>
    <connection from="j40_j41" to="j41_j31" fromLane="1" toLane="1" via=":j41_3_0" tl="j41" linkIndex="3" dir="l" state="o"/>
    <connection from="j41_j31" to="j31_j32" fromLane="1" toLane="1" via=":j31_3_0" tl="j31" linkIndex="3" dir="r" state="o"/>
    <connection from="j41_j31" to="j31_j21" fromLane="1" toLane="1" via=":j31_4_0" tl="j31" linkIndex="4" dir="s" state="o"/>
    <connection from="j41_j31" to="j31_j30" fromLane="1" toLane="1" via=":j31_5_0" tl="j31" linkIndex="5" dir="l" state="o"/>
    <connection from="j41_j40" to="j40_j30" fromLane="1" toLane="1" via=":j40_0_0" dir="r" state="M"/>
    <connection from="j41_j42" to="j42_j43" fromLane="1" toLane="1" via=":j42_2_0" dir="s" state="w"/>
    <connection from="j41_j42" to="j42_j32" fromLane="1" toLane="1" via=":j42_3_0" dir="l" state="w"/>
    <connection from="j42_j32" to="j32_j33" fromLane="1" toLane="1" via=":j32_3_0" tl="j32" linkIndex="3" dir="r" state="o"/>
    <connection from="j42_j32" to="j32_j22" fromLane="1" toLane="1" via=":j32_4_0" tl="j32" linkIndex="4" dir="s" state="o"/>
    <connection from="j42_j32" to="j32_j31" fromLane="1" toLane="1" via=":j32_5_0" tl="j32" linkIndex="5" dir="l" state="o"/>
    <connection from="j42_j41" to="j41_j31" fromLane="1" toLane="1" via=":j41_0_0" tl="j41" linkIndex="0" dir="r" state="o"/>
    <connection from="j42_j41" to="j41_j40" fromLane="1" toLane="1" via=":j41_1_0" tl="j41" linkIndex="1" dir="s" state="o"/>
    <connection from="j42_j43" to="j43_j33" fromLane="1" toLane="1" via=":j43_0_0" dir="l" state="M"/>
    <connection from="j43_j33" to="j33_j23" fromLane="1" toLane="1" via=":j33_0_0" tl="j33" linkIndex="0" dir="s" state="o"/>
    <connection from="j43_j33" to="j33_j32" fromLane="1" toLane="1" via=":j33_1_0" tl="j33" linkIndex="1" dir="l" state="o"/>
    <connection from="j43_j42" to="j42_j32" fromLane="1" toLane="1" via=":j42_0_0" dir="r" state="w"/>
    <connection from="j43_j42" to="j42_j41" fromLane="1" toLane="1" via=":j42_1_0" dir="s" state="w"/>

    <connection from=":j00_0" to="j00_j10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j00_1" to="j00_j01" fromLane="0" toLane="1" via=":j00_2_0" dir="r" state="m"/>
    <connection from=":j00_2" to="j00_j01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j01_0" to="j01_j00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j01_1" to="j01_j11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j01_2" to="j01_j02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j01_3" to="j01_j00" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j01_4" to="j01_j11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j01_5" to="j01_j02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j02_0" to="j02_j01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j02_1" to="j02_j12" fromLane="0" toLane="1" via=":j02_6_0" dir="l" state="m"/>
    <connection from=":j02_6" to="j02_j12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j02_2" to="j02_j03" fromLane="0" toLane="1" via=":j02_7_0" dir="r" state="m"/>
    <connection from=":j02_7" to="j02_j03" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j02_3" to="j02_j01" fromLane="0" toLane="1" via=":j02_8_0" dir="l" state="m"/>
    <connection from=":j02_8" to="j02_j01" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j02_4" to="j02_j12" fromLane="0" toLane="1" via=":j02_9_0" dir="r" state="m"/>
    <connection from=":j02_9" to="j02_j12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j02_5" to="j02_j03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j03_0" to="j03_j02" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j03_1" to="j03_j13" fromLane="0" toLane="1" via=":j03_2_0" dir="r" state="m"/>
    <connection from=":j03_2" to="j03_j13" fromLane="0" toLane="1" dir="r" state="m"/>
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
    <connection from=":j12_0" to="j12_j02" fromLane="0" toLane="1" via=":j12_12_0" dir="r" state="m"/>
    <connection from=":j12_12" to="j12_j02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j12_1" to="j12_j11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j12_2" to="j12_j22" fromLane="0" toLane="1" via=":j12_13_0" dir="l" state="m"/>
    <connection from=":j12_13" to="j12_j22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j12_3" to="j12_j13" fromLane="0" toLane="1" via=":j12_14_0" dir="r" state="m"/>
    <connection from=":j12_14" to="j12_j13" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j12_4" to="j12_j02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j12_5" to="j12_j11" fromLane="0" toLane="1" via=":j12_15_0" dir="l" state="m"/>
    <connection from=":j12_15" to="j12_j11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j12_6" to="j12_j22" fromLane="0" toLane="1" via=":j12_16_0" dir="r" state="m"/>
    <connection from=":j12_16" to="j12_j22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j12_7" to="j12_j13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j12_8" to="j12_j02" fromLane="0" toLane="1" via=":j12_17_0" dir="l" state="m"/>
    <connection from=":j12_17" to="j12_j02" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j12_9" to="j12_j11" fromLane="0" toLane="1" via=":j12_18_0" dir="r" state="m"/>
    <connection from=":j12_18" to="j12_j11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j12_10" to="j12_j22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j12_11" to="j12_j13" fromLane="0" toLane="1" via=":j12_19_0" dir="l" state="m"/>
    <connection from=":j12_19" to="j12_j13" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j13_0" to="j13_j03" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j13_1" to="j13_j12" fromLane="0" toLane="1" via=":j13_6_0" dir="l" state="m"/>
    <connection from=":j13_6" to="j13_j12" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j13_2" to="j13_j23" fromLane="0" toLane="1" via=":j13_7_0" dir="r" state="m"/>
    <connection from=":j13_7" to="j13_j23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j13_3" to="j13_j03" fromLane="0" toLane="1" via=":j13_8_0" dir="l" state="m"/>
    <connection from=":j13_8" to="j13_j03" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j13_4" to="j13_j12" fromLane="0" toLane="1" via=":j13_9_0" dir="r" state="m"/>
    <connection from=":j13_9" to="j13_j12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j13_5" to="j13_j23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_0" to="j20_j10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j20_1" to="j20_j30" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j20_2" to="j20_j21" fromLane="0" toLane="1" via=":j20_6_0" dir="r" state="m"/>
    <connection from=":j20_6" to="j20_j21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j20_3" to="j20_j10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_4" to="j20_j30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_5" to="j20_j21" fromLane="0" toLane="1" via=":j20_7_0" dir="l" state="m"/>
    <connection from=":j20_7" to="j20_j21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j21_0" to="j21_j11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_1" to="j21_j20" fromLane="0" toLane="1" via=":j21_6_0" dir="l" state="m"/>
    <connection from=":j21_6" to="j21_j20" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j21_2" to="j21_j31" fromLane="0" toLane="1" via=":j21_7_0" dir="r" state="m"/>
    <connection from=":j21_7" to="j21_j31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j21_3" to="j21_j11" fromLane="0" toLane="1" via=":j21_8_0" dir="l" state="m"/>
    <connection from=":j21_8" to="j21_j11" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j21_4" to="j21_j20" fromLane="0" toLane="1" via=":j21_9_0" dir="r" state="m"/>
    <connection from=":j21_9" to="j21_j20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j21_5" to="j21_j31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j22_0" to="j22_j12" fromLane="0" toLane="1" via=":j22_6_0" dir="r" state="m"/>
    <connection from=":j22_6" to="j22_j12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j22_1" to="j22_j32" fromLane="0" toLane="1" via=":j22_7_0" dir="l" state="m"/>
    <connection from=":j22_7" to="j22_j32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j22_2" to="j22_j23" fromLane="0" toLane="1" via=":j22_8_0" dir="r" state="m"/>
    <connection from=":j22_8" to="j22_j23" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j22_3" to="j22_j12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j22_4" to="j22_j32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j22_5" to="j22_j23" fromLane="0" toLane="1" via=":j22_9_0" dir="l" state="m"/>
    <connection from=":j22_9" to="j22_j23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j23_0" to="j23_j13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j23_1" to="j23_j22" fromLane="0" toLane="1" via=":j23_6_0" dir="l" state="m"/>
    <connection from=":j23_6" to="j23_j22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j23_2" to="j23_j33" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j23_3" to="j23_j13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j23_4" to="j23_j22" fromLane="0" toLane="1" via=":j23_7_0" dir="r" state="m"/>
    <connection from=":j23_7" to="j23_j22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j23_5" to="j23_j33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j30_0" to="j30_j20" fromLane="0" toLane="1" via=":j30_6_0" dir="r" state="m"/>
    <connection from=":j30_6" to="j30_j20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j30_1" to="j30_j40" fromLane="0" toLane="1" via=":j30_7_0" dir="l" state="m"/>
    <connection from=":j30_7" to="j30_j40" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j30_2" to="j30_j31" fromLane="0" toLane="1" via=":j30_8_0" dir="r" state="m"/>
    <connection from=":j30_8" to="j30_j31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j30_3" to="j30_j20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j30_4" to="j30_j40" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j30_5" to="j30_j31" fromLane="0" toLane="1" via=":j30_9_0" dir="l" state="m"/>
    <connection from=":j30_9" to="j30_j31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j31_0" to="j31_j21" fromLane="0" toLane="1" via=":j31_12_0" dir="r" state="m"/>
    <connection from=":j31_12" to="j31_j21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j31_1" to="j31_j30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j31_2" to="j31_j41" fromLane="0" toLane="1" via=":j31_13_0" dir="l" state="m"/>
    <connection from=":j31_13" to="j31_j41" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j31_3" to="j31_j32" fromLane="0" toLane="1" via=":j31_14_0" dir="r" state="m"/>
    <connection from=":j31_14" to="j31_j32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j31_4" to="j31_j21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j31_5" to="j31_j30" fromLane="0" toLane="1" via=":j31_15_0" dir="l" state="m"/>
    <connection from=":j31_15" to="j31_j30" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j31_6" to="j31_j41" fromLane="0" toLane="1" via=":j31_16_0" dir="r" state="m"/>
    <connection from=":j31_16" to="j31_j41" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j31_7" to="j31_j32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j31_8" to="j31_j21" fromLane="0" toLane="1" via=":j31_17_0" dir="l" state="m"/>
    <connection from=":j31_17" to="j31_j21" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j31_9" to="j31_j30" fromLane="0" toLane="1" via=":j31_18_0" dir="r" state="m"/>
    <connection from=":j31_18" to="j31_j30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j31_10" to="j31_j41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j31_11" to="j31_j32" fromLane="0" toLane="1" via=":j31_19_0" dir="l" state="m"/>
    <connection from=":j31_19" to="j31_j32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j32_0" to="j32_j22" fromLane="0" toLane="1" via=":j32_12_0" dir="r" state="m"/>
    <connection from=":j32_12" to="j32_j22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j32_1" to="j32_j31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j32_2" to="j32_j42" fromLane="0" toLane="1" via=":j32_13_0" dir="l" state="m"/>
    <connection from=":j32_13" to="j32_j42" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j32_3" to="j32_j33" fromLane="0" toLane="1" via=":j32_14_0" dir="r" state="m"/>
    <connection from=":j32_14" to="j32_j33" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j32_4" to="j32_j22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j32_5" to="j32_j31" fromLane="0" toLane="1" via=":j32_15_0" dir="l" state="m"/>
    <connection from=":j32_15" to="j32_j31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j32_6" to="j32_j42" fromLane="0" toLane="1" via=":j32_16_0" dir="r" state="m"/>
    <connection from=":j32_16" to="j32_j42" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j32_7" to="j32_j33" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j32_8" to="j32_j22" fromLane="0" toLane="1" via=":j32_17_0" dir="l" state="m"/>
    <connection from=":j32_17" to="j32_j22" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j32_9" to="j32_j31" fromLane="0" toLane="1" via=":j32_18_0" dir="r" state="m"/>
    <connection from=":j32_18" to="j32_j31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j32_10" to="j32_j42" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j32_11" to="j32_j33" fromLane="0" toLane="1" via=":j32_19_0" dir="l" state="m"/>
    <connection from=":j32_19" to="j32_j33" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j33_0" to="j33_j23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j33_1" to="j33_j32" fromLane="0" toLane="1" via=":j33_6_0" dir="l" state="m"/>
    <connection from=":j33_6" to="j33_j32" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j33_2" to="j33_j43" fromLane="0" toLane="1" via=":j33_7_0" dir="r" state="m"/>
    <connection from=":j33_7" to="j33_j43" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j33_3" to="j33_j23" fromLane="0" toLane="1" via=":j33_8_0" dir="l" state="m"/>
    <connection from=":j33_8" to="j33_j23" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j33_4" to="j33_j32" fromLane="0" toLane="1" via=":j33_9_0" dir="r" state="m"/>
    <connection from=":j33_9" to="j33_j32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j33_5" to="j33_j43" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j40_0" to="j40_j30" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j40_1" to="j40_j41" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j41_0" to="j41_j31" fromLane="0" toLane="1" via=":j41_6_0" dir="r" state="m"/>
    <connection from=":j41_6" to="j41_j31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j41_1" to="j41_j40" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j41_2" to="j41_j42" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j41_3" to="j41_j31" fromLane="0" toLane="1" via=":j41_7_0" dir="l" state="m"/>
    <connection from=":j41_7" to="j41_j31" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j41_4" to="j41_j40" fromLane="0" toLane="1" via=":j41_8_0" dir="r" state="m"/>
    <connection from=":j41_8" to="j41_j40" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j41_5" to="j41_j42" fromLane="0" toLane="1" via=":j41_9_0" dir="l" state="m"/>
    <connection from=":j41_9" to="j41_j42" fromLane="0" toLane="1" dir="l" state="m"/>
    <connection from=":j42_0" to="j42_j32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j42_1" to="j42_j41" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j42_2" to="j42_j43" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j42_3" to="j42_j32" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j42_4" to="j42_j41" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j42_5" to="j42_j43" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j43_0" to="j43_j33" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j43_1" to="j43_j42" fromLane="0" toLane="1" via=":j43_2_0" dir="r" state="m"/>
    <connection from=":j43_2" to="j43_j42" fromLane="0" toLane="1" dir="r" state="m"/>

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
    <connection from=":j02_c1" to=":j02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_c2" to=":j02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_w0" to=":j02_c2" fromLane="0" toLane="0" tl="j02" linkIndex="8" dir="s" state="M"/>
    <connection from=":j02_w0" to="j02_j01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j03_j02" to=":j02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_w1" to=":j02_c0" fromLane="0" toLane="0" tl="j02" linkIndex="6" dir="s" state="M"/>
    <connection from=":j02_w1" to="j02_j03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j12_j02" to=":j02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_w2" to=":j02_c1" fromLane="0" toLane="0" tl="j02" linkIndex="7" dir="s" state="M"/>
    <connection from=":j02_w2" to="j02_j12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j01_j02" to=":j02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j03_c0" to=":j03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j03_w0" to="j03_j02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j13_j03" to=":j03_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j03_w1" to=":j03_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j03_w1" to="j03_j13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j02_j03" to=":j03_w1" fromLane="0" toLane="0" dir="s" state="M"/>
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
    <connection from=":j12_c3" to=":j12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_w0" to=":j12_c3" fromLane="0" toLane="0" tl="j12" linkIndex="15" dir="s" state="M"/>
    <connection from=":j12_w0" to="j12_j02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j13_j12" to=":j12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_w1" to=":j12_c0" fromLane="0" toLane="0" tl="j12" linkIndex="12" dir="s" state="M"/>
    <connection from=":j12_w1" to="j12_j13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j22_j12" to=":j12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_w2" to=":j12_c1" fromLane="0" toLane="0" tl="j12" linkIndex="13" dir="s" state="M"/>
    <connection from=":j12_w2" to="j12_j22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j11_j12" to=":j12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_w3" to=":j12_c2" fromLane="0" toLane="0" tl="j12" linkIndex="14" dir="s" state="M"/>
    <connection from=":j12_w3" to="j12_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j02_j12" to=":j12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_c0" to=":j13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_c1" to=":j13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_c2" to=":j13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_w0" to=":j13_c2" fromLane="0" toLane="0" tl="j13" linkIndex="8" dir="s" state="M"/>
    <connection from=":j13_w0" to="j13_j03" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j23_j13" to=":j13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_w1" to=":j13_c0" fromLane="0" toLane="0" tl="j13" linkIndex="6" dir="s" state="M"/>
    <connection from=":j13_w1" to="j13_j23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j12_j13" to=":j13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j13_w2" to=":j13_c1" fromLane="0" toLane="0" tl="j13" linkIndex="7" dir="s" state="M"/>
    <connection from=":j13_w2" to="j13_j12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j03_j13" to=":j13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_c0" to=":j20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_c1" to=":j20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_c2" to=":j20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_w0" to=":j20_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j20_w0" to="j20_j10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j21_j20" to=":j20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_w1" to=":j20_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j20_w1" to="j20_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j30_j20" to=":j20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_w2" to=":j20_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j20_w2" to="j20_j30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j10_j20" to=":j20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_c0" to=":j21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_c1" to=":j21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_c2" to=":j21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_w0" to=":j21_c2" fromLane="0" toLane="0" tl="j21" linkIndex="8" dir="s" state="M"/>
    <connection from=":j21_w0" to="j21_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j31_j21" to=":j21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_w1" to=":j21_c0" fromLane="0" toLane="0" tl="j21" linkIndex="6" dir="s" state="M"/>
    <connection from=":j21_w1" to="j21_j31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j20_j21" to=":j21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_w2" to=":j21_c1" fromLane="0" toLane="0" tl="j21" linkIndex="7" dir="s" state="M"/>
    <connection from=":j21_w2" to="j21_j20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j11_j21" to=":j21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_c0" to=":j22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_c1" to=":j22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_c2" to=":j22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_w0" to=":j22_c2" fromLane="0" toLane="0" tl="j22" linkIndex="8" dir="s" state="M"/>
    <connection from=":j22_w0" to="j22_j12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j23_j22" to=":j22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_w1" to=":j22_c0" fromLane="0" toLane="0" tl="j22" linkIndex="6" dir="s" state="M"/>
    <connection from=":j22_w1" to="j22_j23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j32_j22" to=":j22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_w2" to=":j22_c1" fromLane="0" toLane="0" tl="j22" linkIndex="7" dir="s" state="M"/>
    <connection from=":j22_w2" to="j22_j32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j12_j22" to=":j22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j23_c0" to=":j23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j23_c1" to=":j23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j23_c2" to=":j23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j23_w0" to=":j23_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j23_w0" to="j23_j13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j33_j23" to=":j23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j23_w1" to=":j23_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j23_w1" to="j23_j33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j22_j23" to=":j23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j23_w2" to=":j23_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j23_w2" to="j23_j22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j13_j23" to=":j23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_c0" to=":j30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_c1" to=":j30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_c2" to=":j30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_w0" to=":j30_c2" fromLane="0" toLane="0" tl="j30" linkIndex="8" dir="s" state="M"/>
    <connection from=":j30_w0" to="j30_j20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j31_j30" to=":j30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_w1" to=":j30_c0" fromLane="0" toLane="0" tl="j30" linkIndex="6" dir="s" state="M"/>
    <connection from=":j30_w1" to="j30_j31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j40_j30" to=":j30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_w2" to=":j30_c1" fromLane="0" toLane="0" tl="j30" linkIndex="7" dir="s" state="M"/>
    <connection from=":j30_w2" to="j30_j40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j20_j30" to=":j30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_c0" to=":j31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_c1" to=":j31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_c2" to=":j31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_c3" to=":j31_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_w0" to=":j31_c3" fromLane="0" toLane="0" tl="j31" linkIndex="15" dir="s" state="M"/>
    <connection from=":j31_w0" to="j31_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j32_j31" to=":j31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_w1" to=":j31_c0" fromLane="0" toLane="0" tl="j31" linkIndex="12" dir="s" state="M"/>
    <connection from=":j31_w1" to="j31_j32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j41_j31" to=":j31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_w2" to=":j31_c1" fromLane="0" toLane="0" tl="j31" linkIndex="13" dir="s" state="M"/>
    <connection from=":j31_w2" to="j31_j41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j30_j31" to=":j31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_w3" to=":j31_c2" fromLane="0" toLane="0" tl="j31" linkIndex="14" dir="s" state="M"/>
    <connection from=":j31_w3" to="j31_j30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j21_j31" to=":j31_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_c0" to=":j32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_c1" to=":j32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_c2" to=":j32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_c3" to=":j32_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_w0" to=":j32_c3" fromLane="0" toLane="0" tl="j32" linkIndex="15" dir="s" state="M"/>
    <connection from=":j32_w0" to="j32_j22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j33_j32" to=":j32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_w1" to=":j32_c0" fromLane="0" toLane="0" tl="j32" linkIndex="12" dir="s" state="M"/>
    <connection from=":j32_w1" to="j32_j33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j42_j32" to=":j32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_w2" to=":j32_c1" fromLane="0" toLane="0" tl="j32" linkIndex="13" dir="s" state="M"/>
    <connection from=":j32_w2" to="j32_j42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j31_j32" to=":j32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_w3" to=":j32_c2" fromLane="0" toLane="0" tl="j32" linkIndex="14" dir="s" state="M"/>
    <connection from=":j32_w3" to="j32_j31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j22_j32" to=":j32_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j33_c0" to=":j33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j33_c1" to=":j33_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j33_c2" to=":j33_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j33_w0" to=":j33_c2" fromLane="0" toLane="0" tl="j33" linkIndex="8" dir="s" state="M"/>
    <connection from=":j33_w0" to="j33_j23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j43_j33" to=":j33_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j33_w1" to=":j33_c0" fromLane="0" toLane="0" tl="j33" linkIndex="6" dir="s" state="M"/>
    <connection from=":j33_w1" to="j33_j43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j32_j33" to=":j33_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j33_w2" to=":j33_c1" fromLane="0" toLane="0" tl="j33" linkIndex="7" dir="s" state="M"/>
    <connection from=":j33_w2" to="j33_j32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j23_j33" to=":j33_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j40_c0" to=":j40_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j40_w0" to="j40_j30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j41_j40" to=":j40_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j40_w1" to=":j40_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j40_w1" to="j40_j41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j30_j40" to=":j40_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j41_c0" to=":j41_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j41_c1" to=":j41_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j41_c2" to=":j41_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j41_w0" to=":j41_c2" fromLane="0" toLane="0" tl="j41" linkIndex="8" dir="s" state="M"/>
    <connection from=":j41_w0" to="j41_j31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j42_j41" to=":j41_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j41_w1" to=":j41_c0" fromLane="0" toLane="0" tl="j41" linkIndex="6" dir="s" state="M"/>
    <connection from=":j41_w1" to="j41_j42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j40_j41" to=":j41_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j41_w2" to=":j41_c1" fromLane="0" toLane="0" tl="j41" linkIndex="7" dir="s" state="M"/>
    <connection from=":j41_w2" to="j41_j40" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j31_j41" to=":j41_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j42_c0" to=":j42_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j42_c1" to=":j42_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j42_c2" to=":j42_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j42_w0" to=":j42_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j42_w0" to="j42_j32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j43_j42" to=":j42_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j42_w1" to=":j42_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j42_w1" to="j42_j43" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j41_j42" to=":j42_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j42_w2" to=":j42_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j42_w2" to="j42_j41" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j32_j42" to=":j42_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j43_c0" to=":j43_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j43_w0" to="j43_j33" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j42_j43" to=":j43_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j43_w1" to=":j43_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":j43_w1" to="j43_j42" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j33_j43" to=":j43_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
