<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-12T07:02:21.172279+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="/work/main/sumo_scenarios/towns/town05/town05.nod.xml"/>
        <edge-files value="/work/main/sumo_scenarios/towns/town05/town05.edg.xml"/>
    </input>

    <output>
        <output-file value="/tmp/tmpml2lt8y_/town05.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="-130.00,-130.00,610.00,450.00" origBoundary="-130.00,-130.00,610.00,450.00" projParameter="!"/>

    <edge id=":j00_0" function="internal">
        <lane id=":j00_0_0" index="0" disallow="pedestrian" speed="7.11" length="13.96" width="3.50" shape="-5.25,13.58 -5.82,9.56 -7.51,7.19 -10.34,6.46 -14.29,7.37"/>
    </edge>
    <edge id=":j00_1" function="internal">
        <lane id=":j00_1_0" index="0" disallow="pedestrian" speed="10.33" length="20.22" width="3.50" shape="-1.75,13.58 -0.83,6.87 1.94,2.08 6.55,-0.79 9.00,-1.16"/>
    </edge>
    <edge id=":j00_8" function="internal">
        <lane id=":j00_8_0" index="0" disallow="pedestrian" speed="10.33" length="4.04" width="3.50" shape="9.00,-1.16 13.00,-1.75"/>
    </edge>
    <edge id=":j00_2" function="internal">
        <lane id=":j00_2_0" index="0" disallow="pedestrian" speed="7.70" length="8.89" width="3.50" shape="13.00,5.25 9.61,5.77 7.19,7.33 5.93,9.58"/>
    </edge>
    <edge id=":j00_3" function="internal">
        <lane id=":j00_3_0" index="0" disallow="pedestrian" speed="12.50" length="28.10" width="3.50" shape="13.00,1.75 4.17,2.12 -2.37,3.21 -8.05,4.98 -14.29,7.37"/>
    </edge>
    <edge id=":j00_9" function="internal">
        <lane id=":j00_9_0" index="0" disallow="pedestrian" speed="7.70" length="4.08" width="3.50" shape="5.93,9.58 5.73,9.94 5.25,13.58"/>
    </edge>
    <edge id=":j00_4" function="internal">
        <lane id=":j00_4_0" index="0" disallow="pedestrian" speed="12.50" length="16.05" width="3.50" shape="-2.64,-2.89 1.81,-2.06 4.98,-3.01 8.26,-4.48 13.00,-5.25"/>
        <lane id=":j00_4_1" index="1" disallow="pedestrian" speed="12.50" length="16.05" width="3.50" shape="-2.64,-2.89 1.79,-1.52 4.98,-1.26 8.28,-1.53 13.00,-1.75"/>
    </edge>
    <edge id=":j00_6" function="internal">
        <lane id=":j00_6_0" index="0" disallow="pedestrian" speed="10.40" length="4.33" width="3.50" shape="-2.64,-2.89 -0.72,-1.23 -0.03,0.42"/>
    </edge>
    <edge id=":j00_7" function="internal">
        <lane id=":j00_7_0" index="0" disallow="pedestrian" speed="7.31" length="6.36" width="3.50" shape="-2.64,-2.89 -0.69,-0.71 -2.98,1.85"/>
    </edge>
    <edge id=":j00_10" function="internal">
        <lane id=":j00_10_0" index="0" disallow="pedestrian" speed="10.40" length="13.37" width="3.50" shape="-0.03,0.42 0.65,2.07 1.48,7.01 1.75,13.58"/>
    </edge>
    <edge id=":j00_11" function="internal">
        <lane id=":j00_11_0" index="0" disallow="pedestrian" speed="7.31" length="12.62" width="3.50" shape="-2.98,1.85 -3.10,1.98 -8.19,4.80 -14.29,7.37"/>
    </edge>
    <edge id=":j00_c0" function="crossing" crossingEdges="j00_j01 j01_j00">
        <lane id=":j00_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="7.00,11.58 -7.00,11.58" outlineShape="7.10,13.58 -7.00,13.58 -7.14,11.74 -7.54,10.29 -8.01,9.58 7.88,9.58 7.49,10.36 7.12,11.84"/>
    </edge>
    <edge id=":j00_c1" function="crossing" crossingEdges="j00_j10 j10_j00">
        <lane id=":j00_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="11.00,-7.00 11.00,7.00" outlineShape="13.00,-7.10 13.00,7.00 11.41,7.13 10.06,7.54 9.00,8.18 9.00,-6.36 10.15,-6.72"/>
    </edge>
    <edge id=":j00_w0" function="walkingarea">
        <lane id=":j00_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="-13.66,9.01 -12.77,11.34 -9.50,13.58 -7.00,13.58 -7.14,11.74 -7.54,10.29 -8.22,9.24 -9.18,8.59 -10.40,8.33 -11.90,8.47"/>
    </edge>
    <edge id=":j00_w1" function="walkingarea">
        <lane id=":j00_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="7.00,13.58 9.50,13.58 13.00,9.50 13.00,7.00 11.41,7.13 10.06,7.54 8.96,8.21 8.10,9.15 7.49,10.36 7.12,11.84"/>
    </edge>
    <edge id=":j00_w2" function="walkingarea">
        <lane id=":j00_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.92" width="4.00" shape="13.00,-7.00 13.00,-9.50 -1.11,-6.86 -2.01,-4.52 0.66,-3.80 2.74,-3.82 4.48,-4.35 6.13,-5.17 7.94,-6.03 10.15,-6.72"/>
    </edge>
    <edge id=":j01_0" function="internal">
        <lane id=":j01_0_0" index="0" disallow="pedestrian" speed="7.60" length="16.15" width="3.50" shape="-5.25,176.50 -5.82,171.20 -7.51,167.92 -10.34,166.64 -14.29,167.37"/>
    </edge>
    <edge id=":j01_1" function="internal">
        <lane id=":j01_1_0" index="0" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="-5.25,176.50 -5.25,143.50"/>
        <lane id=":j01_1_1" index="1" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="-1.75,176.50 -1.75,143.50"/>
    </edge>
    <edge id=":j01_3" function="internal">
        <lane id=":j01_3_0" index="0" disallow="pedestrian" speed="10.81" length="7.46" width="3.50" shape="-1.75,176.50 -0.89,169.09"/>
    </edge>
    <edge id=":j01_17" function="internal">
        <lane id=":j01_17_0" index="0" disallow="pedestrian" speed="10.81" length="19.21" width="3.50" shape="-0.89,169.09 -0.83,168.52 1.94,162.81 6.55,159.39 13.00,158.25"/>
    </edge>
    <edge id=":j01_4" function="internal">
        <lane id=":j01_4_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="13.00,168.75 9.61,169.23 7.19,170.69 6.10,172.50"/>
    </edge>
    <edge id=":j01_5" function="internal">
        <lane id=":j01_5_0" index="0" disallow="pedestrian" speed="12.50" length="27.59" width="3.50" shape="13.00,165.25 4.27,165.08 -2.28,164.96 -8.02,165.53 -14.29,167.37"/>
    </edge>
    <edge id=":j01_6" function="internal">
        <lane id=":j01_6_0" index="0" disallow="pedestrian" speed="10.81" length="6.37" width="3.50" shape="13.00,161.75 6.73,160.64"/>
    </edge>
    <edge id=":j01_18" function="internal">
        <lane id=":j01_18_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="6.10,172.50 5.73,173.11 5.25,176.50"/>
    </edge>
    <edge id=":j01_19" function="internal">
        <lane id=":j01_19_0" index="0" disallow="pedestrian" speed="10.81" length="20.30" width="3.50" shape="6.73,160.64 6.55,160.61 1.94,157.19 -0.83,151.48 -1.75,143.50"/>
    </edge>
    <edge id=":j01_7" function="internal">
        <lane id=":j01_7_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="5.25,143.50 5.73,146.89 7.19,149.31 9.00,150.40"/>
    </edge>
    <edge id=":j01_8" function="internal">
        <lane id=":j01_8_0" index="0" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="5.25,143.50 5.25,176.50"/>
        <lane id=":j01_8_1" index="1" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="1.75,143.50 1.75,176.50"/>
    </edge>
    <edge id=":j01_10" function="internal">
        <lane id=":j01_10_0" index="0" disallow="pedestrian" speed="12.50" length="7.00" width="3.50" shape="1.75,143.50 0.89,150.45"/>
    </edge>
    <edge id=":j01_20" function="internal">
        <lane id=":j01_20_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="9.00,150.40 9.61,150.77 13.00,151.25"/>
    </edge>
    <edge id=":j01_21" function="internal">
        <lane id=":j01_21_0" index="0" disallow="pedestrian" speed="12.50" length="23.77" width="3.50" shape="0.89,150.45 0.75,151.63 -2.26,158.32 -7.27,163.57 -14.29,167.37"/>
    </edge>
    <edge id=":j01_11" function="internal">
        <lane id=":j01_11_0" index="0" disallow="pedestrian" speed="7.60" length="12.13" width="3.50" shape="-14.29,152.63 -10.34,153.36 -7.51,152.08 -5.82,148.80 -5.68,147.50"/>
    </edge>
    <edge id=":j01_12" function="internal">
        <lane id=":j01_12_0" index="0" disallow="pedestrian" speed="12.50" length="27.77" width="3.50" shape="-14.29,152.63 -8.01,153.93 -2.27,153.29 4.28,151.97 13.00,151.25"/>
        <lane id=":j01_12_1" index="1" disallow="pedestrian" speed="12.50" length="27.77" width="3.50" shape="-14.29,152.63 -8.02,154.47 -2.28,155.04 4.27,154.92 13.00,154.75"/>
        <lane id=":j01_12_2" index="2" disallow="pedestrian" speed="12.50" length="27.77" width="3.50" shape="-14.29,152.63 -8.05,155.02 -2.37,156.79 4.17,157.88 13.00,158.25"/>
    </edge>
    <edge id=":j01_15" function="internal">
        <lane id=":j01_15_0" index="0" disallow="pedestrian" speed="12.50" length="15.95" width="3.50" shape="-14.29,152.63 -7.27,156.43 -2.26,161.68 -1.97,162.32"/>
    </edge>
    <edge id=":j01_16" function="internal">
        <lane id=":j01_16_0" index="0" disallow="pedestrian" speed="7.42" length="14.87" width="3.50" shape="-14.29,152.63 -9.99,155.76 -8.56,160.00 -9.99,164.24 -10.48,164.59"/>
    </edge>
    <edge id=":j01_22" function="internal">
        <lane id=":j01_22_0" index="0" disallow="pedestrian" speed="7.60" length="4.02" width="3.50" shape="-5.68,147.50 -5.25,143.50"/>
    </edge>
    <edge id=":j01_23" function="internal">
        <lane id=":j01_23_0" index="0" disallow="pedestrian" speed="12.50" length="14.82" width="3.50" shape="-1.97,162.32 0.75,168.37 1.75,176.50"/>
    </edge>
    <edge id=":j01_24" function="internal">
        <lane id=":j01_24_0" index="0" disallow="pedestrian" speed="7.42" length="4.72" width="3.50" shape="-10.48,164.59 -14.29,167.37"/>
    </edge>
    <edge id=":j01_c0" function="crossing" crossingEdges="j01_j02 j02_j01">
        <lane id=":j01_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="7.00,174.50 -7.00,174.50" outlineShape="7.10,176.50 -7.10,176.50 -7.14,173.88 -7.40,172.50 8.08,172.50 7.49,173.56 7.12,174.91"/>
    </edge>
    <edge id=":j01_c1" function="crossing" crossingEdges="j01_j11 j11_j01">
        <lane id=":j01_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="11.00,149.50 11.00,170.50" outlineShape="13.00,149.40 13.00,170.60 11.41,170.62 10.06,170.99 9.00,171.58 9.00,148.42 10.06,149.01 11.41,149.38"/>
    </edge>
    <edge id=":j01_c2" function="crossing" crossingEdges="j01_j00 j00_j01">
        <lane id=":j01_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="-7.00,145.50 7.00,145.50" outlineShape="-7.10,143.50 7.10,143.50 7.12,145.09 7.49,146.44 8.08,147.50 -7.40,147.50 -7.14,146.12"/>
    </edge>
    <edge id=":j01_w0" function="walkingarea">
        <lane id=":j01_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.99" width="4.00" shape="-13.66,169.01 -12.77,171.34 -9.50,176.50 -7.00,176.50 -7.14,173.88 -7.54,171.78 -8.22,170.20 -9.18,169.13 -10.40,168.57 -11.90,168.53"/>
    </edge>
    <edge id=":j01_w1" function="walkingarea">
        <lane id=":j01_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="7.00,176.50 9.50,176.50 13.00,173.00 13.00,170.50 11.41,170.62 10.06,170.99 8.96,171.60 8.10,172.46 7.49,173.56 7.12,174.91"/>
    </edge>
    <edge id=":j01_w2" function="walkingarea">
        <lane id=":j01_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="13.00,149.50 13.00,147.00 9.50,143.50 7.00,143.50 7.12,145.09 7.49,146.44 8.10,147.54 8.96,148.40 10.06,149.01 11.41,149.38"/>
    </edge>
    <edge id=":j01_w3" function="walkingarea">
        <lane id=":j01_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.99" width="4.00" shape="-7.00,143.50 -9.50,143.50 -12.77,148.66 -13.66,150.99 -11.90,151.47 -10.40,151.43 -9.18,150.87 -8.22,149.80 -7.54,148.22 -7.14,146.12"/>
    </edge>
    <edge id=":j02_0" function="internal">
        <lane id=":j02_0_0" index="0" disallow="pedestrian" speed="12.50" length="16.23" width="3.50" shape="13.00,325.25 8.26,324.48 4.98,323.01 1.81,322.06 -2.64,322.89"/>
    </edge>
    <edge id=":j02_1" function="internal">
        <lane id=":j02_1_0" index="0" disallow="pedestrian" speed="10.33" length="6.72" width="3.50" shape="13.00,321.75 6.55,320.79 6.38,320.69"/>
    </edge>
    <edge id=":j02_8" function="internal">
        <lane id=":j02_8_0" index="0" disallow="pedestrian" speed="10.33" length="17.54" width="3.50" shape="6.38,320.69 1.94,317.92 -0.83,313.13 -1.75,306.42"/>
    </edge>
    <edge id=":j02_2" function="internal">
        <lane id=":j02_2_0" index="0" disallow="pedestrian" speed="7.70" length="8.82" width="3.50" shape="5.25,306.42 5.73,310.06 7.19,312.67 9.00,313.84"/>
    </edge>
    <edge id=":j02_3" function="internal">
        <lane id=":j02_3_0" index="0" disallow="pedestrian" speed="10.40" length="17.70" width="3.50" shape="1.75,306.42 1.48,312.99 0.65,317.93 -0.72,321.23 -2.64,322.89"/>
    </edge>
    <edge id=":j02_9" function="internal">
        <lane id=":j02_9_0" index="0" disallow="pedestrian" speed="7.70" length="4.16" width="3.50" shape="9.00,313.84 9.61,314.23 13.00,314.75"/>
    </edge>
    <edge id=":j02_4" function="internal">
        <lane id=":j02_4_0" index="0" disallow="pedestrian" speed="7.11" length="9.90" width="3.50" shape="-14.29,312.63 -10.34,313.54 -7.51,312.81 -5.82,310.44"/>
    </edge>
    <edge id=":j02_5" function="internal">
        <lane id=":j02_5_0" index="0" disallow="pedestrian" speed="12.50" length="27.84" width="3.50" shape="-14.29,312.63 -8.02,314.47 -2.28,315.04 4.27,314.92 13.00,314.75"/>
        <lane id=":j02_5_1" index="1" disallow="pedestrian" speed="12.50" length="27.84" width="3.50" shape="-14.29,312.63 -8.05,315.02 -2.37,316.79 4.17,317.88 13.00,318.25"/>
    </edge>
    <edge id=":j02_7" function="internal">
        <lane id=":j02_7_0" index="0" disallow="pedestrian" speed="7.31" length="15.27" width="3.50" shape="-14.29,312.63 -8.19,315.20 -3.10,318.02 -1.21,320.12"/>
    </edge>
    <edge id=":j02_10" function="internal">
        <lane id=":j02_10_0" index="0" disallow="pedestrian" speed="7.11" length="4.06" width="3.50" shape="-5.82,310.44 -5.25,306.42"/>
    </edge>
    <edge id=":j02_11" function="internal">
        <lane id=":j02_11_0" index="0" disallow="pedestrian" speed="7.31" length="3.71" width="3.50" shape="-1.21,320.12 -0.69,320.71 -2.64,322.89"/>
    </edge>
    <edge id=":j02_c0" function="crossing" crossingEdges="j02_j12 j12_j02">
        <lane id=":j02_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="11.00,313.00 11.00,327.00" outlineShape="13.00,313.00 13.00,327.00 10.15,326.72 9.00,326.36 9.00,311.82 10.06,312.46 11.41,312.87"/>
    </edge>
    <edge id=":j02_c1" function="crossing" crossingEdges="j02_j01 j01_j02">
        <lane id=":j02_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="-7.00,308.42 7.00,308.42" outlineShape="-7.10,306.42 7.00,306.42 7.12,308.16 7.49,309.64 7.88,310.42 -8.01,310.42 -7.54,309.71 -7.14,308.26"/>
    </edge>
    <edge id=":j02_w0" function="walkingarea">
        <lane id=":j02_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.92" width="4.00" shape="-2.01,324.52 -1.11,326.86 13.00,329.50 13.00,327.00 10.15,326.72 7.94,326.03 6.13,325.17 4.48,324.35 2.74,323.82 0.66,323.80"/>
    </edge>
    <edge id=":j02_w1" function="walkingarea">
        <lane id=":j02_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="13.00,313.00 13.00,310.50 9.50,306.42 7.00,306.42 7.12,308.16 7.49,309.64 8.10,310.85 8.96,311.79 10.06,312.46 11.41,312.87"/>
    </edge>
    <edge id=":j02_w2" function="walkingarea">
        <lane id=":j02_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="-7.00,306.42 -9.50,306.42 -12.77,308.66 -13.66,310.99 -11.90,311.53 -10.40,311.67 -9.18,311.41 -8.22,310.76 -7.54,309.71 -7.14,308.26"/>
    </edge>
    <edge id=":j10_0" function="internal">
        <lane id=":j10_0_0" index="0" disallow="pedestrian" speed="7.70" length="8.89" width="3.50" shape="154.75,13.00 154.23,9.61 152.67,7.19 150.42,5.93"/>
    </edge>
    <edge id=":j10_1" function="internal">
        <lane id=":j10_1_0" index="0" disallow="pedestrian" speed="12.50" length="27.59" width="3.50" shape="154.75,13.00 154.92,4.27 155.04,-2.28 154.47,-8.02 152.63,-14.29"/>
    </edge>
    <edge id=":j10_2" function="internal">
        <lane id=":j10_2_0" index="0" disallow="pedestrian" speed="10.33" length="6.72" width="3.50" shape="158.25,13.00 159.21,6.55 159.31,6.38"/>
    </edge>
    <edge id=":j10_16" function="internal">
        <lane id=":j10_16_0" index="0" disallow="pedestrian" speed="7.70" length="4.08" width="3.50" shape="150.42,5.93 150.06,5.73 146.42,5.25"/>
    </edge>
    <edge id=":j10_17" function="internal">
        <lane id=":j10_17_0" index="0" disallow="pedestrian" speed="10.33" length="17.54" width="3.50" shape="159.31,6.38 162.08,1.94 166.87,-0.83 173.58,-1.75"/>
    </edge>
    <edge id=":j10_3" function="internal">
        <lane id=":j10_3_0" index="0" disallow="pedestrian" speed="7.70" length="8.82" width="3.50" shape="173.58,5.25 169.94,5.73 167.33,7.19 166.16,9.00"/>
    </edge>
    <edge id=":j10_4" function="internal">
        <lane id=":j10_4_0" index="0" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="173.58,5.25 146.42,5.25"/>
        <lane id=":j10_4_1" index="1" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="173.58,1.75 146.42,1.75"/>
    </edge>
    <edge id=":j10_6" function="internal">
        <lane id=":j10_6_0" index="0" disallow="pedestrian" speed="12.50" length="5.94" width="3.50" shape="173.58,1.75 167.71,0.89"/>
    </edge>
    <edge id=":j10_18" function="internal">
        <lane id=":j10_18_0" index="0" disallow="pedestrian" speed="7.70" length="4.16" width="3.50" shape="166.16,9.00 165.77,9.61 165.25,13.00"/>
    </edge>
    <edge id=":j10_19" function="internal">
        <lane id=":j10_19_0" index="0" disallow="pedestrian" speed="12.50" length="22.27" width="3.50" shape="167.71,0.89 166.73,0.75 160.95,-2.26 156.25,-7.27 152.63,-14.29"/>
    </edge>
    <edge id=":j10_7" function="internal">
        <lane id=":j10_7_0" index="0" disallow="pedestrian" speed="7.11" length="9.90" width="3.50" shape="167.37,-14.29 166.46,-10.34 167.19,-7.51 169.56,-5.82"/>
    </edge>
    <edge id=":j10_8" function="internal">
        <lane id=":j10_8_0" index="0" disallow="pedestrian" speed="12.50" length="27.84" width="3.50" shape="167.37,-14.29 165.53,-8.02 164.96,-2.28 165.08,4.27 165.25,13.00"/>
        <lane id=":j10_8_1" index="1" disallow="pedestrian" speed="12.50" length="27.84" width="3.50" shape="167.37,-14.29 164.98,-8.05 163.21,-2.37 162.12,4.17 161.75,13.00"/>
    </edge>
    <edge id=":j10_10" function="internal">
        <lane id=":j10_10_0" index="0" disallow="pedestrian" speed="12.50" length="16.30" width="3.50" shape="167.37,-14.29 163.75,-7.27 159.05,-2.26 157.69,-1.55"/>
    </edge>
    <edge id=":j10_11" function="internal">
        <lane id=":j10_11_0" index="0" disallow="pedestrian" speed="7.42" length="14.87" width="3.50" shape="167.37,-14.29 164.24,-9.99 160.00,-8.56 155.76,-9.99 155.41,-10.48"/>
    </edge>
    <edge id=":j10_20" function="internal">
        <lane id=":j10_20_0" index="0" disallow="pedestrian" speed="7.11" length="4.06" width="3.50" shape="169.56,-5.82 173.58,-5.25"/>
    </edge>
    <edge id=":j10_21" function="internal">
        <lane id=":j10_21_0" index="0" disallow="pedestrian" speed="12.50" length="11.91" width="3.50" shape="157.69,-1.55 153.27,0.75 146.42,1.75"/>
    </edge>
    <edge id=":j10_22" function="internal">
        <lane id=":j10_22_0" index="0" disallow="pedestrian" speed="7.42" length="4.72" width="3.50" shape="155.41,-10.48 152.63,-14.29"/>
    </edge>
    <edge id=":j10_12" function="internal">
        <lane id=":j10_12_0" index="0" disallow="pedestrian" speed="7.11" length="13.96" width="3.50" shape="146.42,-5.25 150.44,-5.82 152.81,-7.51 153.54,-10.34 152.63,-14.29"/>
    </edge>
    <edge id=":j10_13" function="internal">
        <lane id=":j10_13_0" index="0" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="146.42,-5.25 173.58,-5.25"/>
        <lane id=":j10_13_1" index="1" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="146.42,-1.75 173.58,-1.75"/>
    </edge>
    <edge id=":j10_15" function="internal">
        <lane id=":j10_15_0" index="0" disallow="pedestrian" speed="10.33" length="6.30" width="3.50" shape="146.42,-1.75 152.66,-0.89"/>
    </edge>
    <edge id=":j10_23" function="internal">
        <lane id=":j10_23_0" index="0" disallow="pedestrian" speed="10.33" length="17.95" width="3.50" shape="152.66,-0.89 153.13,-0.83 157.92,1.94 160.79,6.55 161.75,13.00"/>
    </edge>
    <edge id=":j10_c0" function="crossing" crossingEdges="j10_j11 j11_j10">
        <lane id=":j10_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="167.00,11.00 153.00,11.00" outlineShape="167.10,13.00 152.90,13.00 152.87,11.41 152.46,10.06 151.82,9.00 168.18,9.00 167.54,10.06 167.13,11.41"/>
    </edge>
    <edge id=":j10_c1" function="crossing" crossingEdges="j10_j20 j20_j10">
        <lane id=":j10_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="171.58,-7.00 171.58,7.00" outlineShape="173.58,-7.10 173.58,7.10 171.84,7.12 170.36,7.49 169.58,7.88 169.58,-8.01 170.29,-7.54 171.74,-7.14"/>
    </edge>
    <edge id=":j10_c2" function="crossing" crossingEdges="j10_j00 j00_j10">
        <lane id=":j10_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="148.42,7.00 148.42,-7.00" outlineShape="146.42,7.10 146.42,-7.10 148.26,-7.14 149.71,-7.54 150.42,-8.01 150.42,7.88 149.64,7.49 148.16,7.12"/>
    </edge>
    <edge id=":j10_w0" function="walkingarea">
        <lane id=":j10_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="146.42,7.00 146.42,9.50 150.50,13.00 153.00,13.00 152.87,11.41 152.46,10.06 151.79,8.96 150.85,8.10 149.64,7.49 148.16,7.12"/>
    </edge>
    <edge id=":j10_w1" function="walkingarea">
        <lane id=":j10_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="167.00,13.00 169.50,13.00 173.58,9.50 173.58,7.00 171.84,7.12 170.36,7.49 169.15,8.10 168.21,8.96 167.54,10.06 167.13,11.41"/>
    </edge>
    <edge id=":j10_w2" function="walkingarea">
        <lane id=":j10_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="173.58,-7.00 173.58,-9.50 171.34,-12.77 169.01,-13.66 168.47,-11.90 168.33,-10.40 168.59,-9.18 169.24,-8.22 170.29,-7.54 171.74,-7.14"/>
    </edge>
    <edge id=":j10_w3" function="walkingarea">
        <lane id=":j10_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="150.99,-13.66 148.66,-12.77 146.42,-9.50 146.42,-7.00 148.26,-7.14 149.71,-7.54 150.76,-8.22 151.41,-9.18 151.67,-10.40 151.53,-11.90"/>
    </edge>
    <edge id=":j11_0" function="internal">
        <lane id=":j11_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="154.75,176.50 154.27,173.11 152.81,170.69 151.00,169.60"/>
    </edge>
    <edge id=":j11_1" function="internal">
        <lane id=":j11_1_0" index="0" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="154.75,176.50 154.75,143.50"/>
        <lane id=":j11_1_1" index="1" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="158.25,176.50 158.25,143.50"/>
    </edge>
    <edge id=":j11_3" function="internal">
        <lane id=":j11_3_0" index="0" disallow="pedestrian" speed="10.81" length="7.46" width="3.50" shape="158.25,176.50 159.11,169.09"/>
    </edge>
    <edge id=":j11_18" function="internal">
        <lane id=":j11_18_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="151.00,169.60 150.39,169.23 147.00,168.75"/>
    </edge>
    <edge id=":j11_19" function="internal">
        <lane id=":j11_19_0" index="0" disallow="pedestrian" speed="10.81" length="19.21" width="3.50" shape="159.11,169.09 159.17,168.52 161.94,162.81 166.55,159.39 173.00,158.25"/>
    </edge>
    <edge id=":j11_4" function="internal">
        <lane id=":j11_4_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="173.00,168.75 169.61,169.23 167.19,170.69 166.10,172.50"/>
    </edge>
    <edge id=":j11_5" function="internal">
        <lane id=":j11_5_0" index="0" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="173.00,168.75 147.00,168.75"/>
        <lane id=":j11_5_1" index="1" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="173.00,165.25 147.00,165.25"/>
        <lane id=":j11_5_2" index="2" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="173.00,161.75 147.00,161.75"/>
    </edge>
    <edge id=":j11_8" function="internal">
        <lane id=":j11_8_0" index="0" disallow="pedestrian" speed="10.81" length="4.96" width="3.50" shape="173.00,161.75 168.11,160.89"/>
    </edge>
    <edge id=":j11_20" function="internal">
        <lane id=":j11_20_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="166.10,172.50 165.73,173.11 165.25,176.50"/>
    </edge>
    <edge id=":j11_21" function="internal">
        <lane id=":j11_21_0" index="0" disallow="pedestrian" speed="10.81" length="21.71" width="3.50" shape="168.11,160.89 166.55,160.61 161.94,157.19 159.17,151.48 158.25,143.50"/>
    </edge>
    <edge id=":j11_9" function="internal">
        <lane id=":j11_9_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="165.25,143.50 165.73,146.89 167.19,149.31 169.00,150.40"/>
    </edge>
    <edge id=":j11_10" function="internal">
        <lane id=":j11_10_0" index="0" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="165.25,143.50 165.25,176.50"/>
        <lane id=":j11_10_1" index="1" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="161.75,143.50 161.75,176.50"/>
    </edge>
    <edge id=":j11_12" function="internal">
        <lane id=":j11_12_0" index="0" disallow="pedestrian" speed="10.81" length="7.46" width="3.50" shape="161.75,143.50 160.89,150.91"/>
    </edge>
    <edge id=":j11_22" function="internal">
        <lane id=":j11_22_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="169.00,150.40 169.61,150.77 173.00,151.25"/>
    </edge>
    <edge id=":j11_23" function="internal">
        <lane id=":j11_23_0" index="0" disallow="pedestrian" speed="10.81" length="19.21" width="3.50" shape="160.89,150.91 160.83,151.48 158.06,157.19 153.45,160.61 147.00,161.75"/>
    </edge>
    <edge id=":j11_13" function="internal">
        <lane id=":j11_13_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="147.00,151.25 150.39,150.77 152.81,149.31 153.90,147.50"/>
    </edge>
    <edge id=":j11_14" function="internal">
        <lane id=":j11_14_0" index="0" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="147.00,151.25 173.00,151.25"/>
        <lane id=":j11_14_1" index="1" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="147.00,154.75 173.00,154.75"/>
        <lane id=":j11_14_2" index="2" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="147.00,158.25 173.00,158.25"/>
    </edge>
    <edge id=":j11_17" function="internal">
        <lane id=":j11_17_0" index="0" disallow="pedestrian" speed="10.81" length="4.96" width="3.50" shape="147.00,158.25 151.89,159.11"/>
    </edge>
    <edge id=":j11_24" function="internal">
        <lane id=":j11_24_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="153.90,147.50 154.27,146.89 154.75,143.50"/>
    </edge>
    <edge id=":j11_25" function="internal">
        <lane id=":j11_25_0" index="0" disallow="pedestrian" speed="10.81" length="21.71" width="3.50" shape="151.89,159.11 153.45,159.39 158.06,162.81 160.83,168.52 161.75,176.50"/>
    </edge>
    <edge id=":j11_c0" function="crossing" crossingEdges="j11_j12 j12_j11">
        <lane id=":j11_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="167.00,174.50 153.00,174.50" outlineShape="167.10,176.50 152.90,176.50 152.88,174.91 152.51,173.56 151.92,172.50 168.08,172.50 167.49,173.56 167.12,174.91"/>
    </edge>
    <edge id=":j11_c1" function="crossing" crossingEdges="j11_j21 j21_j11">
        <lane id=":j11_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="171.00,149.50 171.00,170.50" outlineShape="173.00,149.40 173.00,170.60 171.41,170.62 170.06,170.99 169.00,171.58 169.00,148.42 170.06,149.01 171.41,149.38"/>
    </edge>
    <edge id=":j11_c2" function="crossing" crossingEdges="j11_j10 j10_j11">
        <lane id=":j11_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="153.00,145.50 167.00,145.50" outlineShape="152.90,143.50 167.10,143.50 167.12,145.09 167.49,146.44 168.08,147.50 151.92,147.50 152.51,146.44 152.88,145.09"/>
    </edge>
    <edge id=":j11_c3" function="crossing" crossingEdges="j11_j01 j01_j11">
        <lane id=":j11_c3_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="149.00,170.50 149.00,149.50" outlineShape="147.00,170.60 147.00,149.40 148.59,149.38 149.94,149.01 151.00,148.42 151.00,171.58 149.94,170.99 148.59,170.62"/>
    </edge>
    <edge id=":j11_w0" function="walkingarea">
        <lane id=":j11_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="147.00,170.50 147.00,173.00 150.50,176.50 153.00,176.50 152.88,174.91 152.51,173.56 151.90,172.46 151.04,171.60 149.94,170.99 148.59,170.62"/>
    </edge>
    <edge id=":j11_w1" function="walkingarea">
        <lane id=":j11_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="167.00,176.50 169.50,176.50 173.00,173.00 173.00,170.50 171.41,170.62 170.06,170.99 168.96,171.60 168.10,172.46 167.49,173.56 167.12,174.91"/>
    </edge>
    <edge id=":j11_w2" function="walkingarea">
        <lane id=":j11_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="173.00,149.50 173.00,147.00 169.50,143.50 167.00,143.50 167.12,145.09 167.49,146.44 168.10,147.54 168.96,148.40 170.06,149.01 171.41,149.38"/>
    </edge>
    <edge id=":j11_w3" function="walkingarea">
        <lane id=":j11_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="153.00,143.50 150.50,143.50 147.00,147.00 147.00,149.50 148.59,149.38 149.94,149.01 151.04,148.40 151.90,147.54 152.51,146.44 152.88,145.09"/>
    </edge>
    <edge id=":j12_0" function="internal">
        <lane id=":j12_0_0" index="0" disallow="pedestrian" speed="7.11" length="13.96" width="3.50" shape="173.58,325.25 169.56,325.82 167.19,327.51 166.46,330.34 167.37,334.29"/>
    </edge>
    <edge id=":j12_1" function="internal">
        <lane id=":j12_1_0" index="0" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="173.58,325.25 146.42,325.25"/>
        <lane id=":j12_1_1" index="1" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="173.58,321.75 146.42,321.75"/>
    </edge>
    <edge id=":j12_3" function="internal">
        <lane id=":j12_3_0" index="0" disallow="pedestrian" speed="10.33" length="6.30" width="3.50" shape="173.58,321.75 167.34,320.89"/>
    </edge>
    <edge id=":j12_16" function="internal">
        <lane id=":j12_16_0" index="0" disallow="pedestrian" speed="10.33" length="17.95" width="3.50" shape="167.34,320.89 166.87,320.83 162.08,318.06 159.21,313.45 158.25,307.00"/>
    </edge>
    <edge id=":j12_4" function="internal">
        <lane id=":j12_4_0" index="0" disallow="pedestrian" speed="7.70" length="8.89" width="3.50" shape="165.25,307.00 165.77,310.39 167.33,312.81 169.58,314.07"/>
    </edge>
    <edge id=":j12_5" function="internal">
        <lane id=":j12_5_0" index="0" disallow="pedestrian" speed="12.50" length="27.59" width="3.50" shape="165.25,307.00 165.08,315.73 164.96,322.28 165.53,328.02 167.37,334.29"/>
    </edge>
    <edge id=":j12_6" function="internal">
        <lane id=":j12_6_0" index="0" disallow="pedestrian" speed="10.33" length="6.72" width="3.50" shape="161.75,307.00 160.79,313.45 160.69,313.62"/>
    </edge>
    <edge id=":j12_17" function="internal">
        <lane id=":j12_17_0" index="0" disallow="pedestrian" speed="7.70" length="4.08" width="3.50" shape="169.58,314.07 169.94,314.27 173.58,314.75"/>
    </edge>
    <edge id=":j12_18" function="internal">
        <lane id=":j12_18_0" index="0" disallow="pedestrian" speed="10.33" length="17.54" width="3.50" shape="160.69,313.62 157.92,318.06 153.13,320.83 146.42,321.75"/>
    </edge>
    <edge id=":j12_7" function="internal">
        <lane id=":j12_7_0" index="0" disallow="pedestrian" speed="7.70" length="8.82" width="3.50" shape="146.42,314.75 150.06,314.27 152.67,312.81 153.84,311.00"/>
    </edge>
    <edge id=":j12_8" function="internal">
        <lane id=":j12_8_0" index="0" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="146.42,314.75 173.58,314.75"/>
        <lane id=":j12_8_1" index="1" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="146.42,318.25 173.58,318.25"/>
    </edge>
    <edge id=":j12_10" function="internal">
        <lane id=":j12_10_0" index="0" disallow="pedestrian" speed="12.50" length="5.94" width="3.50" shape="146.42,318.25 152.29,319.11"/>
    </edge>
    <edge id=":j12_19" function="internal">
        <lane id=":j12_19_0" index="0" disallow="pedestrian" speed="7.70" length="4.16" width="3.50" shape="153.84,311.00 154.23,310.39 154.75,307.00"/>
    </edge>
    <edge id=":j12_20" function="internal">
        <lane id=":j12_20_0" index="0" disallow="pedestrian" speed="12.50" length="22.27" width="3.50" shape="152.29,319.11 153.27,319.25 159.05,322.26 163.75,327.27 167.37,334.29"/>
    </edge>
    <edge id=":j12_11" function="internal">
        <lane id=":j12_11_0" index="0" disallow="pedestrian" speed="7.11" length="9.90" width="3.50" shape="152.63,334.29 153.54,330.34 152.81,327.51 150.44,325.82"/>
    </edge>
    <edge id=":j12_12" function="internal">
        <lane id=":j12_12_0" index="0" disallow="pedestrian" speed="12.50" length="27.84" width="3.50" shape="152.63,334.29 154.47,328.02 155.04,322.28 154.92,315.73 154.75,307.00"/>
        <lane id=":j12_12_1" index="1" disallow="pedestrian" speed="12.50" length="27.84" width="3.50" shape="152.63,334.29 155.02,328.05 156.79,322.37 157.88,315.83 158.25,307.00"/>
    </edge>
    <edge id=":j12_14" function="internal">
        <lane id=":j12_14_0" index="0" disallow="pedestrian" speed="12.50" length="16.30" width="3.50" shape="152.63,334.29 156.25,327.27 160.95,322.26 162.31,321.55"/>
    </edge>
    <edge id=":j12_15" function="internal">
        <lane id=":j12_15_0" index="0" disallow="pedestrian" speed="7.42" length="14.87" width="3.50" shape="152.63,334.29 155.76,329.99 160.00,328.56 164.24,329.99 164.59,330.48"/>
    </edge>
    <edge id=":j12_21" function="internal">
        <lane id=":j12_21_0" index="0" disallow="pedestrian" speed="7.11" length="4.06" width="3.50" shape="150.44,325.82 146.42,325.25"/>
    </edge>
    <edge id=":j12_22" function="internal">
        <lane id=":j12_22_0" index="0" disallow="pedestrian" speed="12.50" length="11.91" width="3.50" shape="162.31,321.55 166.73,319.25 173.58,318.25"/>
    </edge>
    <edge id=":j12_23" function="internal">
        <lane id=":j12_23_0" index="0" disallow="pedestrian" speed="7.42" length="4.72" width="3.50" shape="164.59,330.48 167.37,334.29"/>
    </edge>
    <edge id=":j12_c0" function="crossing" crossingEdges="j12_j22 j22_j12">
        <lane id=":j12_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="171.58,313.00 171.58,327.00" outlineShape="173.58,313.00 173.58,327.00 171.74,327.14 170.29,327.54 169.58,328.01 169.58,312.12 170.36,312.51 171.84,312.88"/>
    </edge>
    <edge id=":j12_c1" function="crossing" crossingEdges="j12_j11 j11_j12">
        <lane id=":j12_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="153.00,309.00 167.00,309.00" outlineShape="152.90,307.00 167.10,307.00 167.13,308.59 167.54,309.94 168.18,311.00 151.82,311.00 152.46,309.94 152.87,308.59"/>
    </edge>
    <edge id=":j12_c2" function="crossing" crossingEdges="j12_j02 j02_j12">
        <lane id=":j12_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="148.42,327.00 148.42,313.00" outlineShape="146.42,327.00 146.42,313.00 148.16,312.88 149.64,312.51 150.42,312.12 150.42,328.01 149.71,327.54 148.26,327.14"/>
    </edge>
    <edge id=":j12_w0" function="walkingarea">
        <lane id=":j12_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="169.01,333.66 171.34,332.77 173.58,329.50 173.58,327.00 171.74,327.14 170.29,327.54 169.24,328.22 168.59,329.18 168.33,330.40 168.47,331.90"/>
    </edge>
    <edge id=":j12_w1" function="walkingarea">
        <lane id=":j12_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="173.58,313.00 173.58,310.50 169.50,307.00 167.00,307.00 167.13,308.59 167.54,309.94 168.21,311.04 169.15,311.90 170.36,312.51 171.84,312.88"/>
    </edge>
    <edge id=":j12_w2" function="walkingarea">
        <lane id=":j12_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="153.00,307.00 150.50,307.00 146.42,310.50 146.42,313.00 148.16,312.88 149.64,312.51 150.85,311.90 151.79,311.04 152.46,309.94 152.87,308.59"/>
    </edge>
    <edge id=":j12_w3" function="walkingarea">
        <lane id=":j12_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="146.42,327.00 146.42,329.50 148.66,332.77 150.99,333.66 151.53,331.90 151.67,330.40 151.41,329.18 150.76,328.22 149.71,327.54 148.26,327.14"/>
    </edge>
    <edge id=":j20_0" function="internal">
        <lane id=":j20_0_0" index="0" disallow="pedestrian" speed="7.70" length="8.89" width="3.50" shape="314.75,13.00 314.23,9.61 312.67,7.19 310.42,5.93"/>
    </edge>
    <edge id=":j20_1" function="internal">
        <lane id=":j20_1_0" index="0" disallow="pedestrian" speed="12.50" length="27.59" width="3.50" shape="314.75,13.00 314.92,4.27 315.04,-2.28 314.47,-8.02 312.63,-14.29"/>
    </edge>
    <edge id=":j20_2" function="internal">
        <lane id=":j20_2_0" index="0" disallow="pedestrian" speed="10.33" length="6.72" width="3.50" shape="318.25,13.00 319.21,6.55 319.31,6.38"/>
    </edge>
    <edge id=":j20_16" function="internal">
        <lane id=":j20_16_0" index="0" disallow="pedestrian" speed="7.70" length="4.08" width="3.50" shape="310.42,5.93 310.06,5.73 306.42,5.25"/>
    </edge>
    <edge id=":j20_17" function="internal">
        <lane id=":j20_17_0" index="0" disallow="pedestrian" speed="10.33" length="17.54" width="3.50" shape="319.31,6.38 322.08,1.94 326.87,-0.83 333.58,-1.75"/>
    </edge>
    <edge id=":j20_3" function="internal">
        <lane id=":j20_3_0" index="0" disallow="pedestrian" speed="7.70" length="8.82" width="3.50" shape="333.58,5.25 329.94,5.73 327.33,7.19 326.16,9.00"/>
    </edge>
    <edge id=":j20_4" function="internal">
        <lane id=":j20_4_0" index="0" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="333.58,5.25 306.42,5.25"/>
        <lane id=":j20_4_1" index="1" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="333.58,1.75 306.42,1.75"/>
    </edge>
    <edge id=":j20_6" function="internal">
        <lane id=":j20_6_0" index="0" disallow="pedestrian" speed="12.50" length="5.94" width="3.50" shape="333.58,1.75 327.71,0.89"/>
    </edge>
    <edge id=":j20_18" function="internal">
        <lane id=":j20_18_0" index="0" disallow="pedestrian" speed="7.70" length="4.16" width="3.50" shape="326.16,9.00 325.77,9.61 325.25,13.00"/>
    </edge>
    <edge id=":j20_19" function="internal">
        <lane id=":j20_19_0" index="0" disallow="pedestrian" speed="12.50" length="22.27" width="3.50" shape="327.71,0.89 326.73,0.75 320.95,-2.26 316.25,-7.27 312.63,-14.29"/>
    </edge>
    <edge id=":j20_7" function="internal">
        <lane id=":j20_7_0" index="0" disallow="pedestrian" speed="7.11" length="9.90" width="3.50" shape="327.37,-14.29 326.46,-10.34 327.19,-7.51 329.56,-5.82"/>
    </edge>
    <edge id=":j20_8" function="internal">
        <lane id=":j20_8_0" index="0" disallow="pedestrian" speed="12.50" length="27.84" width="3.50" shape="327.37,-14.29 325.53,-8.02 324.96,-2.28 325.08,4.27 325.25,13.00"/>
        <lane id=":j20_8_1" index="1" disallow="pedestrian" speed="12.50" length="27.84" width="3.50" shape="327.37,-14.29 324.98,-8.05 323.21,-2.37 322.12,4.17 321.75,13.00"/>
    </edge>
    <edge id=":j20_10" function="internal">
        <lane id=":j20_10_0" index="0" disallow="pedestrian" speed="12.50" length="16.30" width="3.50" shape="327.37,-14.29 323.75,-7.27 319.05,-2.26 317.69,-1.55"/>
    </edge>
    <edge id=":j20_11" function="internal">
        <lane id=":j20_11_0" index="0" disallow="pedestrian" speed="7.42" length="14.87" width="3.50" shape="327.37,-14.29 324.24,-9.99 320.00,-8.56 315.76,-9.99 315.41,-10.48"/>
    </edge>
    <edge id=":j20_20" function="internal">
        <lane id=":j20_20_0" index="0" disallow="pedestrian" speed="7.11" length="4.06" width="3.50" shape="329.56,-5.82 333.58,-5.25"/>
    </edge>
    <edge id=":j20_21" function="internal">
        <lane id=":j20_21_0" index="0" disallow="pedestrian" speed="12.50" length="11.91" width="3.50" shape="317.69,-1.55 313.27,0.75 306.42,1.75"/>
    </edge>
    <edge id=":j20_22" function="internal">
        <lane id=":j20_22_0" index="0" disallow="pedestrian" speed="7.42" length="4.72" width="3.50" shape="315.41,-10.48 312.63,-14.29"/>
    </edge>
    <edge id=":j20_12" function="internal">
        <lane id=":j20_12_0" index="0" disallow="pedestrian" speed="7.11" length="13.96" width="3.50" shape="306.42,-5.25 310.44,-5.82 312.81,-7.51 313.54,-10.34 312.63,-14.29"/>
    </edge>
    <edge id=":j20_13" function="internal">
        <lane id=":j20_13_0" index="0" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="306.42,-5.25 333.58,-5.25"/>
        <lane id=":j20_13_1" index="1" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="306.42,-1.75 333.58,-1.75"/>
    </edge>
    <edge id=":j20_15" function="internal">
        <lane id=":j20_15_0" index="0" disallow="pedestrian" speed="10.33" length="6.30" width="3.50" shape="306.42,-1.75 312.66,-0.89"/>
    </edge>
    <edge id=":j20_23" function="internal">
        <lane id=":j20_23_0" index="0" disallow="pedestrian" speed="10.33" length="17.95" width="3.50" shape="312.66,-0.89 313.13,-0.83 317.92,1.94 320.79,6.55 321.75,13.00"/>
    </edge>
    <edge id=":j20_c0" function="crossing" crossingEdges="j20_j21 j21_j20">
        <lane id=":j20_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="327.00,11.00 313.00,11.00" outlineShape="327.00,13.00 313.00,13.00 312.87,11.41 312.46,10.06 311.82,9.00 328.18,9.00 327.54,10.06 327.13,11.41"/>
    </edge>
    <edge id=":j20_c1" function="crossing" crossingEdges="j20_j30 j30_j20">
        <lane id=":j20_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="331.58,-7.00 331.58,7.00" outlineShape="333.58,-7.10 333.58,7.10 331.84,7.12 330.36,7.49 329.58,7.88 329.58,-8.01 330.29,-7.54 331.74,-7.14"/>
    </edge>
    <edge id=":j20_c2" function="crossing" crossingEdges="j20_j10 j10_j20">
        <lane id=":j20_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="308.42,7.00 308.42,-7.00" outlineShape="306.42,7.10 306.42,-7.10 308.26,-7.14 309.71,-7.54 310.42,-8.01 310.42,7.88 309.64,7.49 308.16,7.12"/>
    </edge>
    <edge id=":j20_w0" function="walkingarea">
        <lane id=":j20_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="306.42,7.00 306.42,9.50 310.50,13.00 313.00,13.00 312.87,11.41 312.46,10.06 311.79,8.96 310.85,8.10 309.64,7.49 308.16,7.12"/>
    </edge>
    <edge id=":j20_w1" function="walkingarea">
        <lane id=":j20_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="327.00,13.00 329.50,13.00 333.58,9.50 333.58,7.00 331.84,7.12 330.36,7.49 329.15,8.10 328.21,8.96 327.54,10.06 327.13,11.41"/>
    </edge>
    <edge id=":j20_w2" function="walkingarea">
        <lane id=":j20_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="333.58,-7.00 333.58,-9.50 331.34,-12.77 329.01,-13.66 328.47,-11.90 328.33,-10.40 328.59,-9.18 329.24,-8.22 330.29,-7.54 331.74,-7.14"/>
    </edge>
    <edge id=":j20_w3" function="walkingarea">
        <lane id=":j20_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="310.99,-13.66 308.66,-12.77 306.42,-9.50 306.42,-7.00 308.26,-7.14 309.71,-7.54 310.76,-8.22 311.41,-9.18 311.67,-10.40 311.53,-11.90"/>
    </edge>
    <edge id=":j21_0" function="internal">
        <lane id=":j21_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="314.75,176.50 314.27,173.11 312.81,170.69 311.00,169.60"/>
    </edge>
    <edge id=":j21_1" function="internal">
        <lane id=":j21_1_0" index="0" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="314.75,176.50 314.75,143.50"/>
        <lane id=":j21_1_1" index="1" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="318.25,176.50 318.25,143.50"/>
    </edge>
    <edge id=":j21_3" function="internal">
        <lane id=":j21_3_0" index="0" disallow="pedestrian" speed="10.81" length="7.46" width="3.50" shape="318.25,176.50 319.11,169.09"/>
    </edge>
    <edge id=":j21_18" function="internal">
        <lane id=":j21_18_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="311.00,169.60 310.39,169.23 307.00,168.75"/>
    </edge>
    <edge id=":j21_19" function="internal">
        <lane id=":j21_19_0" index="0" disallow="pedestrian" speed="10.81" length="19.21" width="3.50" shape="319.11,169.09 319.17,168.52 321.94,162.81 326.55,159.39 333.00,158.25"/>
    </edge>
    <edge id=":j21_4" function="internal">
        <lane id=":j21_4_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="333.00,168.75 329.61,169.23 327.19,170.69 326.10,172.50"/>
    </edge>
    <edge id=":j21_5" function="internal">
        <lane id=":j21_5_0" index="0" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="333.00,168.75 307.00,168.75"/>
        <lane id=":j21_5_1" index="1" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="333.00,165.25 307.00,165.25"/>
        <lane id=":j21_5_2" index="2" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="333.00,161.75 307.00,161.75"/>
    </edge>
    <edge id=":j21_8" function="internal">
        <lane id=":j21_8_0" index="0" disallow="pedestrian" speed="10.81" length="4.96" width="3.50" shape="333.00,161.75 328.11,160.89"/>
    </edge>
    <edge id=":j21_20" function="internal">
        <lane id=":j21_20_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="326.10,172.50 325.73,173.11 325.25,176.50"/>
    </edge>
    <edge id=":j21_21" function="internal">
        <lane id=":j21_21_0" index="0" disallow="pedestrian" speed="10.81" length="21.71" width="3.50" shape="328.11,160.89 326.55,160.61 321.94,157.19 319.17,151.48 318.25,143.50"/>
    </edge>
    <edge id=":j21_9" function="internal">
        <lane id=":j21_9_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="325.25,143.50 325.73,146.89 327.19,149.31 329.00,150.40"/>
    </edge>
    <edge id=":j21_10" function="internal">
        <lane id=":j21_10_0" index="0" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="325.25,143.50 325.25,176.50"/>
        <lane id=":j21_10_1" index="1" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="321.75,143.50 321.75,176.50"/>
    </edge>
    <edge id=":j21_12" function="internal">
        <lane id=":j21_12_0" index="0" disallow="pedestrian" speed="10.81" length="7.46" width="3.50" shape="321.75,143.50 320.89,150.91"/>
    </edge>
    <edge id=":j21_22" function="internal">
        <lane id=":j21_22_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="329.00,150.40 329.61,150.77 333.00,151.25"/>
    </edge>
    <edge id=":j21_23" function="internal">
        <lane id=":j21_23_0" index="0" disallow="pedestrian" speed="10.81" length="19.21" width="3.50" shape="320.89,150.91 320.83,151.48 318.06,157.19 313.45,160.61 307.00,161.75"/>
    </edge>
    <edge id=":j21_13" function="internal">
        <lane id=":j21_13_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="307.00,151.25 310.39,150.77 312.81,149.31 313.90,147.50"/>
    </edge>
    <edge id=":j21_14" function="internal">
        <lane id=":j21_14_0" index="0" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="307.00,151.25 333.00,151.25"/>
        <lane id=":j21_14_1" index="1" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="307.00,154.75 333.00,154.75"/>
        <lane id=":j21_14_2" index="2" disallow="pedestrian" speed="13.89" length="26.00" width="3.50" shape="307.00,158.25 333.00,158.25"/>
    </edge>
    <edge id=":j21_17" function="internal">
        <lane id=":j21_17_0" index="0" disallow="pedestrian" speed="10.81" length="4.96" width="3.50" shape="307.00,158.25 311.89,159.11"/>
    </edge>
    <edge id=":j21_24" function="internal">
        <lane id=":j21_24_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="313.90,147.50 314.27,146.89 314.75,143.50"/>
    </edge>
    <edge id=":j21_25" function="internal">
        <lane id=":j21_25_0" index="0" disallow="pedestrian" speed="10.81" length="21.71" width="3.50" shape="311.89,159.11 313.45,159.39 318.06,162.81 320.83,168.52 321.75,176.50"/>
    </edge>
    <edge id=":j21_c0" function="crossing" crossingEdges="j21_j22 j22_j21">
        <lane id=":j21_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="327.00,174.50 313.00,174.50" outlineShape="327.00,176.50 313.00,176.50 312.88,174.91 312.51,173.56 311.92,172.50 328.08,172.50 327.49,173.56 327.12,174.91"/>
    </edge>
    <edge id=":j21_c1" function="crossing" crossingEdges="j21_j31 j31_j21">
        <lane id=":j21_c1_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="331.00,149.50 331.00,170.50" outlineShape="333.00,149.40 333.00,170.60 331.41,170.62 330.06,170.99 329.00,171.58 329.00,148.42 330.06,149.01 331.41,149.38"/>
    </edge>
    <edge id=":j21_c2" function="crossing" crossingEdges="j21_j20 j20_j21">
        <lane id=":j21_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="313.00,145.50 327.00,145.50" outlineShape="313.00,143.50 327.00,143.50 327.12,145.09 327.49,146.44 328.08,147.50 311.92,147.50 312.51,146.44 312.88,145.09"/>
    </edge>
    <edge id=":j21_c3" function="crossing" crossingEdges="j21_j11 j11_j21">
        <lane id=":j21_c3_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="309.00,170.50 309.00,149.50" outlineShape="307.00,170.60 307.00,149.40 308.59,149.38 309.94,149.01 311.00,148.42 311.00,171.58 309.94,170.99 308.59,170.62"/>
    </edge>
    <edge id=":j21_w0" function="walkingarea">
        <lane id=":j21_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="307.00,170.50 307.00,173.00 310.50,176.50 313.00,176.50 312.88,174.91 312.51,173.56 311.90,172.46 311.04,171.60 309.94,170.99 308.59,170.62"/>
    </edge>
    <edge id=":j21_w1" function="walkingarea">
        <lane id=":j21_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="327.00,176.50 329.50,176.50 333.00,173.00 333.00,170.50 331.41,170.62 330.06,170.99 328.96,171.60 328.10,172.46 327.49,173.56 327.12,174.91"/>
    </edge>
    <edge id=":j21_w2" function="walkingarea">
        <lane id=":j21_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="333.00,149.50 333.00,147.00 329.50,143.50 327.00,143.50 327.12,145.09 327.49,146.44 328.10,147.54 328.96,148.40 330.06,149.01 331.41,149.38"/>
    </edge>
    <edge id=":j21_w3" function="walkingarea">
        <lane id=":j21_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="313.00,143.50 310.50,143.50 307.00,147.00 307.00,149.50 308.59,149.38 309.94,149.01 311.04,148.40 311.90,147.54 312.51,146.44 312.88,145.09"/>
    </edge>
    <edge id=":j22_0" function="internal">
        <lane id=":j22_0_0" index="0" disallow="pedestrian" speed="7.11" length="13.96" width="3.50" shape="333.58,325.25 329.56,325.82 327.19,327.51 326.46,330.34 327.37,334.29"/>
    </edge>
    <edge id=":j22_1" function="internal">
        <lane id=":j22_1_0" index="0" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="333.58,325.25 306.42,325.25"/>
        <lane id=":j22_1_1" index="1" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="333.58,321.75 306.42,321.75"/>
    </edge>
    <edge id=":j22_3" function="internal">
        <lane id=":j22_3_0" index="0" disallow="pedestrian" speed="10.33" length="6.30" width="3.50" shape="333.58,321.75 327.34,320.89"/>
    </edge>
    <edge id=":j22_16" function="internal">
        <lane id=":j22_16_0" index="0" disallow="pedestrian" speed="10.33" length="17.95" width="3.50" shape="327.34,320.89 326.87,320.83 322.08,318.06 319.21,313.45 318.25,307.00"/>
    </edge>
    <edge id=":j22_4" function="internal">
        <lane id=":j22_4_0" index="0" disallow="pedestrian" speed="7.70" length="8.89" width="3.50" shape="325.25,307.00 325.77,310.39 327.33,312.81 329.58,314.07"/>
    </edge>
    <edge id=":j22_5" function="internal">
        <lane id=":j22_5_0" index="0" disallow="pedestrian" speed="12.50" length="27.59" width="3.50" shape="325.25,307.00 325.08,315.73 324.96,322.28 325.53,328.02 327.37,334.29"/>
    </edge>
    <edge id=":j22_6" function="internal">
        <lane id=":j22_6_0" index="0" disallow="pedestrian" speed="10.33" length="6.72" width="3.50" shape="321.75,307.00 320.79,313.45 320.69,313.62"/>
    </edge>
    <edge id=":j22_17" function="internal">
        <lane id=":j22_17_0" index="0" disallow="pedestrian" speed="7.70" length="4.08" width="3.50" shape="329.58,314.07 329.94,314.27 333.58,314.75"/>
    </edge>
    <edge id=":j22_18" function="internal">
        <lane id=":j22_18_0" index="0" disallow="pedestrian" speed="10.33" length="17.54" width="3.50" shape="320.69,313.62 317.92,318.06 313.13,320.83 306.42,321.75"/>
    </edge>
    <edge id=":j22_7" function="internal">
        <lane id=":j22_7_0" index="0" disallow="pedestrian" speed="7.70" length="8.82" width="3.50" shape="306.42,314.75 310.06,314.27 312.67,312.81 313.84,311.00"/>
    </edge>
    <edge id=":j22_8" function="internal">
        <lane id=":j22_8_0" index="0" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="306.42,314.75 333.58,314.75"/>
        <lane id=":j22_8_1" index="1" disallow="pedestrian" speed="13.89" length="27.16" width="3.50" shape="306.42,318.25 333.58,318.25"/>
    </edge>
    <edge id=":j22_10" function="internal">
        <lane id=":j22_10_0" index="0" disallow="pedestrian" speed="12.50" length="5.94" width="3.50" shape="306.42,318.25 312.29,319.11"/>
    </edge>
    <edge id=":j22_19" function="internal">
        <lane id=":j22_19_0" index="0" disallow="pedestrian" speed="7.70" length="4.16" width="3.50" shape="313.84,311.00 314.23,310.39 314.75,307.00"/>
    </edge>
    <edge id=":j22_20" function="internal">
        <lane id=":j22_20_0" index="0" disallow="pedestrian" speed="12.50" length="22.27" width="3.50" shape="312.29,319.11 313.27,319.25 319.05,322.26 323.75,327.27 327.37,334.29"/>
    </edge>
    <edge id=":j22_11" function="internal">
        <lane id=":j22_11_0" index="0" disallow="pedestrian" speed="7.11" length="9.90" width="3.50" shape="312.63,334.29 313.54,330.34 312.81,327.51 310.44,325.82"/>
    </edge>
    <edge id=":j22_12" function="internal">
        <lane id=":j22_12_0" index="0" disallow="pedestrian" speed="12.50" length="27.84" width="3.50" shape="312.63,334.29 314.47,328.02 315.04,322.28 314.92,315.73 314.75,307.00"/>
        <lane id=":j22_12_1" index="1" disallow="pedestrian" speed="12.50" length="27.84" width="3.50" shape="312.63,334.29 315.02,328.05 316.79,322.37 317.88,315.83 318.25,307.00"/>
    </edge>
    <edge id=":j22_14" function="internal">
        <lane id=":j22_14_0" index="0" disallow="pedestrian" speed="12.50" length="16.30" width="3.50" shape="312.63,334.29 316.25,327.27 320.95,322.26 322.31,321.55"/>
    </edge>
    <edge id=":j22_15" function="internal">
        <lane id=":j22_15_0" index="0" disallow="pedestrian" speed="7.42" length="14.87" width="3.50" shape="312.63,334.29 315.76,329.99 320.00,328.56 324.24,329.99 324.59,330.48"/>
    </edge>
    <edge id=":j22_21" function="internal">
        <lane id=":j22_21_0" index="0" disallow="pedestrian" speed="7.11" length="4.06" width="3.50" shape="310.44,325.82 306.42,325.25"/>
    </edge>
    <edge id=":j22_22" function="internal">
        <lane id=":j22_22_0" index="0" disallow="pedestrian" speed="12.50" length="11.91" width="3.50" shape="322.31,321.55 326.73,319.25 333.58,318.25"/>
    </edge>
    <edge id=":j22_23" function="internal">
        <lane id=":j22_23_0" index="0" disallow="pedestrian" speed="7.42" length="4.72" width="3.50" shape="324.59,330.48 327.37,334.29"/>
    </edge>
    <edge id=":j22_c0" function="crossing" crossingEdges="j22_j32 j32_j22">
        <lane id=":j22_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="331.58,313.00 331.58,327.00" outlineShape="333.58,313.00 333.58,327.00 331.74,327.14 330.29,327.54 329.58,328.01 329.58,312.12 330.36,312.51 331.84,312.88"/>
    </edge>
    <edge id=":j22_c1" function="crossing" crossingEdges="j22_j21 j21_j22">
        <lane id=":j22_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="313.00,309.00 327.00,309.00" outlineShape="313.00,307.00 327.00,307.00 327.13,308.59 327.54,309.94 328.18,311.00 311.82,311.00 312.46,309.94 312.87,308.59"/>
    </edge>
    <edge id=":j22_c2" function="crossing" crossingEdges="j22_j12 j12_j22">
        <lane id=":j22_c2_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="308.42,327.00 308.42,313.00" outlineShape="306.42,327.00 306.42,313.00 308.16,312.88 309.64,312.51 310.42,312.12 310.42,328.01 309.71,327.54 308.26,327.14"/>
    </edge>
    <edge id=":j22_w0" function="walkingarea">
        <lane id=":j22_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="329.01,333.66 331.34,332.77 333.58,329.50 333.58,327.00 331.74,327.14 330.29,327.54 329.24,328.22 328.59,329.18 328.33,330.40 328.47,331.90"/>
    </edge>
    <edge id=":j22_w1" function="walkingarea">
        <lane id=":j22_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="333.58,313.00 333.58,310.50 329.50,307.00 327.00,307.00 327.13,308.59 327.54,309.94 328.21,311.04 329.15,311.90 330.36,312.51 331.84,312.88"/>
    </edge>
    <edge id=":j22_w2" function="walkingarea">
        <lane id=":j22_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="313.00,307.00 310.50,307.00 306.42,310.50 306.42,313.00 308.16,312.88 309.64,312.51 310.85,311.90 311.79,311.04 312.46,309.94 312.87,308.59"/>
    </edge>
    <edge id=":j22_w3" function="walkingarea">
        <lane id=":j22_w3_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="306.42,327.00 306.42,329.50 308.66,332.77 310.99,333.66 311.53,331.90 311.67,330.40 311.41,329.18 310.76,328.22 309.71,327.54 308.26,327.14"/>
    </edge>
    <edge id=":j30_0" function="internal">
        <lane id=":j30_0_0" index="0" disallow="pedestrian" speed="7.70" length="8.82" width="3.50" shape="474.75,13.58 474.27,9.94 472.81,7.33 471.00,6.16"/>
    </edge>
    <edge id=":j30_1" function="internal">
        <lane id=":j30_1_0" index="0" disallow="pedestrian" speed="10.40" length="17.70" width="3.50" shape="478.25,13.58 478.52,7.01 479.35,2.07 480.72,-1.23 482.64,-2.89"/>
    </edge>
    <edge id=":j30_8" function="internal">
        <lane id=":j30_8_0" index="0" disallow="pedestrian" speed="7.70" length="4.16" width="3.50" shape="471.00,6.16 470.39,5.77 467.00,5.25"/>
    </edge>
    <edge id=":j30_2" function="internal">
        <lane id=":j30_2_0" index="0" disallow="pedestrian" speed="7.11" length="9.90" width="3.50" shape="494.29,7.37 490.34,6.46 487.51,7.19 485.82,9.56"/>
    </edge>
    <edge id=":j30_3" function="internal">
        <lane id=":j30_3_0" index="0" disallow="pedestrian" speed="12.50" length="27.84" width="3.50" shape="494.29,7.37 488.02,5.53 482.28,4.96 475.73,5.08 467.00,5.25"/>
        <lane id=":j30_3_1" index="1" disallow="pedestrian" speed="12.50" length="27.84" width="3.50" shape="494.29,7.37 488.05,4.98 482.37,3.21 475.83,2.12 467.00,1.75"/>
    </edge>
    <edge id=":j30_5" function="internal">
        <lane id=":j30_5_0" index="0" disallow="pedestrian" speed="7.31" length="15.27" width="3.50" shape="494.29,7.37 488.19,4.80 483.10,1.98 481.21,-0.12"/>
    </edge>
    <edge id=":j30_9" function="internal">
        <lane id=":j30_9_0" index="0" disallow="pedestrian" speed="7.11" length="4.06" width="3.50" shape="485.82,9.56 485.25,13.58"/>
    </edge>
    <edge id=":j30_10" function="internal">
        <lane id=":j30_10_0" index="0" disallow="pedestrian" speed="7.31" length="3.71" width="3.50" shape="481.21,-0.12 480.69,-0.71 482.64,-2.89"/>
    </edge>
    <edge id=":j30_6" function="internal">
        <lane id=":j30_6_0" index="0" disallow="pedestrian" speed="12.50" length="16.23" width="3.50" shape="467.00,-5.25 471.74,-4.48 475.02,-3.01 478.19,-2.06 482.64,-2.89"/>
    </edge>
    <edge id=":j30_7" function="internal">
        <lane id=":j30_7_0" index="0" disallow="pedestrian" speed="10.33" length="6.72" width="3.50" shape="467.00,-1.75 473.45,-0.79 473.62,-0.69"/>
    </edge>
    <edge id=":j30_11" function="internal">
        <lane id=":j30_11_0" index="0" disallow="pedestrian" speed="10.33" length="17.54" width="3.50" shape="473.62,-0.69 478.06,2.08 480.83,6.87 481.75,13.58"/>
    </edge>
    <edge id=":j30_c0" function="crossing" crossingEdges="j30_j31 j31_j30">
        <lane id=":j30_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="487.00,11.58 473.00,11.58" outlineShape="487.00,13.58 473.00,13.58 472.88,11.84 472.51,10.36 472.12,9.58 488.01,9.58 487.54,10.29 487.14,11.74"/>
    </edge>
    <edge id=":j30_c1" function="crossing" crossingEdges="j30_j20 j20_j30">
        <lane id=":j30_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="469.00,7.00 469.00,-7.00" outlineShape="467.00,7.10 467.00,-7.00 469.85,-6.72 471.00,-6.36 471.00,8.18 469.94,7.54 468.59,7.13"/>
    </edge>
    <edge id=":j30_w0" function="walkingarea">
        <lane id=":j30_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="467.00,7.00 467.00,9.50 470.50,13.58 473.00,13.58 472.88,11.84 472.51,10.36 471.90,9.15 471.04,8.21 469.94,7.54 468.59,7.13"/>
    </edge>
    <edge id=":j30_w1" function="walkingarea">
        <lane id=":j30_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="487.00,13.58 489.50,13.58 492.77,11.34 493.66,9.01 491.90,8.47 490.40,8.33 489.18,8.59 488.22,9.24 487.54,10.29 487.14,11.74"/>
    </edge>
    <edge id=":j30_w2" function="walkingarea">
        <lane id=":j30_w2_0" index="0" allow="pedestrian" speed="2.78" length="9.92" width="4.00" shape="482.01,-4.52 481.11,-6.86 467.00,-9.50 467.00,-7.00 469.85,-6.72 472.06,-6.03 473.87,-5.17 475.52,-4.35 477.26,-3.82 479.34,-3.80"/>
    </edge>
    <edge id=":j31_0" function="internal">
        <lane id=":j31_0_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="474.75,176.50 474.27,173.11 472.81,170.69 471.00,169.60"/>
    </edge>
    <edge id=":j31_1" function="internal">
        <lane id=":j31_1_0" index="0" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="474.75,176.50 474.75,143.50"/>
        <lane id=":j31_1_1" index="1" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="478.25,176.50 478.25,143.50"/>
    </edge>
    <edge id=":j31_3" function="internal">
        <lane id=":j31_3_0" index="0" disallow="pedestrian" speed="12.50" length="7.00" width="3.50" shape="478.25,176.50 479.11,169.55"/>
    </edge>
    <edge id=":j31_17" function="internal">
        <lane id=":j31_17_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="471.00,169.60 470.39,169.23 467.00,168.75"/>
    </edge>
    <edge id=":j31_18" function="internal">
        <lane id=":j31_18_0" index="0" disallow="pedestrian" speed="12.50" length="23.77" width="3.50" shape="479.11,169.55 479.25,168.37 482.26,161.68 487.27,156.43 494.29,152.63"/>
    </edge>
    <edge id=":j31_4" function="internal">
        <lane id=":j31_4_0" index="0" disallow="pedestrian" speed="7.60" length="12.13" width="3.50" shape="494.29,167.37 490.34,166.64 487.51,167.92 485.82,171.20 485.68,172.50"/>
    </edge>
    <edge id=":j31_5" function="internal">
        <lane id=":j31_5_0" index="0" disallow="pedestrian" speed="12.50" length="27.77" width="3.50" shape="494.29,167.37 488.01,166.07 482.27,166.71 475.72,168.03 467.00,168.75"/>
        <lane id=":j31_5_1" index="1" disallow="pedestrian" speed="12.50" length="27.77" width="3.50" shape="494.29,167.37 488.02,165.53 482.28,164.96 475.73,165.08 467.00,165.25"/>
        <lane id=":j31_5_2" index="2" disallow="pedestrian" speed="12.50" length="27.77" width="3.50" shape="494.29,167.37 488.05,164.98 482.37,163.21 475.83,162.12 467.00,161.75"/>
    </edge>
    <edge id=":j31_8" function="internal">
        <lane id=":j31_8_0" index="0" disallow="pedestrian" speed="12.50" length="15.95" width="3.50" shape="494.29,167.37 487.27,163.57 482.26,158.32 481.97,157.68"/>
    </edge>
    <edge id=":j31_9" function="internal">
        <lane id=":j31_9_0" index="0" disallow="pedestrian" speed="7.42" length="14.87" width="3.50" shape="494.29,167.37 489.99,164.24 488.56,160.00 489.99,155.76 490.48,155.41"/>
    </edge>
    <edge id=":j31_19" function="internal">
        <lane id=":j31_19_0" index="0" disallow="pedestrian" speed="7.60" length="4.02" width="3.50" shape="485.68,172.50 485.25,176.50"/>
    </edge>
    <edge id=":j31_20" function="internal">
        <lane id=":j31_20_0" index="0" disallow="pedestrian" speed="12.50" length="14.82" width="3.50" shape="481.97,157.68 479.25,151.63 478.25,143.50"/>
    </edge>
    <edge id=":j31_21" function="internal">
        <lane id=":j31_21_0" index="0" disallow="pedestrian" speed="7.42" length="4.72" width="3.50" shape="490.48,155.41 494.29,152.63"/>
    </edge>
    <edge id=":j31_10" function="internal">
        <lane id=":j31_10_0" index="0" disallow="pedestrian" speed="7.60" length="16.15" width="3.50" shape="485.25,143.50 485.82,148.80 487.51,152.08 490.34,153.36 494.29,152.63"/>
    </edge>
    <edge id=":j31_11" function="internal">
        <lane id=":j31_11_0" index="0" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="485.25,143.50 485.25,176.50"/>
        <lane id=":j31_11_1" index="1" disallow="pedestrian" speed="13.89" length="33.00" width="3.50" shape="481.75,143.50 481.75,176.50"/>
    </edge>
    <edge id=":j31_13" function="internal">
        <lane id=":j31_13_0" index="0" disallow="pedestrian" speed="10.81" length="7.46" width="3.50" shape="481.75,143.50 480.89,150.91"/>
    </edge>
    <edge id=":j31_22" function="internal">
        <lane id=":j31_22_0" index="0" disallow="pedestrian" speed="10.81" length="19.21" width="3.50" shape="480.89,150.91 480.83,151.48 478.06,157.19 473.45,160.61 467.00,161.75"/>
    </edge>
    <edge id=":j31_14" function="internal">
        <lane id=":j31_14_0" index="0" disallow="pedestrian" speed="7.57" length="8.36" width="3.50" shape="467.00,151.25 470.39,150.77 472.81,149.31 473.90,147.50"/>
    </edge>
    <edge id=":j31_15" function="internal">
        <lane id=":j31_15_0" index="0" disallow="pedestrian" speed="12.50" length="27.59" width="3.50" shape="467.00,154.75 475.73,154.92 482.28,155.04 488.02,154.47 494.29,152.63"/>
    </edge>
    <edge id=":j31_16" function="internal">
        <lane id=":j31_16_0" index="0" disallow="pedestrian" speed="10.81" length="6.37" width="3.50" shape="467.00,158.25 473.27,159.36"/>
    </edge>
    <edge id=":j31_23" function="internal">
        <lane id=":j31_23_0" index="0" disallow="pedestrian" speed="7.57" length="4.14" width="3.50" shape="473.90,147.50 474.27,146.89 474.75,143.50"/>
    </edge>
    <edge id=":j31_24" function="internal">
        <lane id=":j31_24_0" index="0" disallow="pedestrian" speed="10.81" length="20.30" width="3.50" shape="473.27,159.36 473.45,159.39 478.06,162.81 480.83,168.52 481.75,176.50"/>
    </edge>
    <edge id=":j31_c0" function="crossing" crossingEdges="j31_j32 j32_j31">
        <lane id=":j31_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="487.00,174.50 473.00,174.50" outlineShape="487.00,176.50 473.00,176.50 472.88,174.91 472.51,173.56 471.92,172.50 487.40,172.50 487.14,173.88"/>
    </edge>
    <edge id=":j31_c1" function="crossing" crossingEdges="j31_j30 j30_j31">
        <lane id=":j31_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="473.00,145.50 487.00,145.50" outlineShape="473.00,143.50 487.00,143.50 487.14,146.12 487.40,147.50 471.92,147.50 472.51,146.44 472.88,145.09"/>
    </edge>
    <edge id=":j31_c2" function="crossing" crossingEdges="j31_j21 j21_j31">
        <lane id=":j31_c2_0" index="0" allow="pedestrian" speed="2.78" length="21.00" width="4.00" shape="469.00,170.50 469.00,149.50" outlineShape="467.00,170.60 467.00,149.40 468.59,149.38 469.94,149.01 471.00,148.42 471.00,171.58 469.94,170.99 468.59,170.62"/>
    </edge>
    <edge id=":j31_w0" function="walkingarea">
        <lane id=":j31_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="467.00,170.50 467.00,173.00 470.50,176.50 473.00,176.50 472.88,174.91 472.51,173.56 471.90,172.46 471.04,171.60 469.94,170.99 468.59,170.62"/>
    </edge>
    <edge id=":j31_w1" function="walkingarea">
        <lane id=":j31_w1_0" index="0" allow="pedestrian" speed="2.78" length="5.99" width="4.00" shape="487.00,176.50 489.50,176.50 492.77,171.34 493.66,169.01 491.90,168.53 490.40,168.57 489.18,169.13 488.22,170.20 487.54,171.78 487.14,173.88"/>
    </edge>
    <edge id=":j31_w2" function="walkingarea">
        <lane id=":j31_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.99" width="4.00" shape="493.66,150.99 492.77,148.66 489.50,143.50 487.00,143.50 487.14,146.12 487.54,148.22 488.22,149.80 489.18,150.87 490.40,151.43 491.90,151.47"/>
    </edge>
    <edge id=":j31_w3" function="walkingarea">
        <lane id=":j31_w3_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="473.00,143.50 470.50,143.50 467.00,147.00 467.00,149.50 468.59,149.38 469.94,149.01 471.04,148.40 471.90,147.54 472.51,146.44 472.88,145.09"/>
    </edge>
    <edge id=":j32_0" function="internal">
        <lane id=":j32_0_0" index="0" disallow="pedestrian" speed="12.50" length="16.05" width="3.50" shape="482.64,322.89 478.19,322.06 475.02,323.01 471.74,324.48 467.00,325.25"/>
        <lane id=":j32_0_1" index="1" disallow="pedestrian" speed="12.50" length="16.05" width="3.50" shape="482.64,322.89 478.21,321.52 475.02,321.26 471.72,321.53 467.00,321.75"/>
    </edge>
    <edge id=":j32_2" function="internal">
        <lane id=":j32_2_0" index="0" disallow="pedestrian" speed="10.40" length="4.33" width="3.50" shape="482.64,322.89 480.72,321.23 480.03,319.58"/>
    </edge>
    <edge id=":j32_3" function="internal">
        <lane id=":j32_3_0" index="0" disallow="pedestrian" speed="7.31" length="6.36" width="3.50" shape="482.64,322.89 480.69,320.71 482.98,318.15"/>
    </edge>
    <edge id=":j32_8" function="internal">
        <lane id=":j32_8_0" index="0" disallow="pedestrian" speed="10.40" length="13.37" width="3.50" shape="480.03,319.58 479.35,317.93 478.52,312.99 478.25,306.42"/>
    </edge>
    <edge id=":j32_9" function="internal">
        <lane id=":j32_9_0" index="0" disallow="pedestrian" speed="7.31" length="12.62" width="3.50" shape="482.98,318.15 483.10,318.02 488.19,315.20 494.29,312.63"/>
    </edge>
    <edge id=":j32_4" function="internal">
        <lane id=":j32_4_0" index="0" disallow="pedestrian" speed="7.11" length="13.96" width="3.50" shape="485.25,306.42 485.82,310.44 487.51,312.81 490.34,313.54 494.29,312.63"/>
    </edge>
    <edge id=":j32_5" function="internal">
        <lane id=":j32_5_0" index="0" disallow="pedestrian" speed="10.33" length="20.22" width="3.50" shape="481.75,306.42 480.83,313.13 478.06,317.92 473.45,320.79 471.00,321.16"/>
    </edge>
    <edge id=":j32_10" function="internal">
        <lane id=":j32_10_0" index="0" disallow="pedestrian" speed="10.33" length="4.04" width="3.50" shape="471.00,321.16 467.00,321.75"/>
    </edge>
    <edge id=":j32_6" function="internal">
        <lane id=":j32_6_0" index="0" disallow="pedestrian" speed="7.70" length="8.89" width="3.50" shape="467.00,314.75 470.39,314.23 472.81,312.67 474.07,310.42"/>
    </edge>
    <edge id=":j32_7" function="internal">
        <lane id=":j32_7_0" index="0" disallow="pedestrian" speed="12.50" length="28.10" width="3.50" shape="467.00,318.25 475.83,317.88 482.37,316.79 488.05,315.02 494.29,312.63"/>
    </edge>
    <edge id=":j32_11" function="internal">
        <lane id=":j32_11_0" index="0" disallow="pedestrian" speed="7.70" length="4.08" width="3.50" shape="474.07,310.42 474.27,310.06 474.75,306.42"/>
    </edge>
    <edge id=":j32_c0" function="crossing" crossingEdges="j32_j31 j31_j32">
        <lane id=":j32_c0_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="473.00,308.42 487.00,308.42" outlineShape="473.00,306.42 487.00,306.42 487.14,308.26 487.54,309.71 488.01,310.42 472.12,310.42 472.51,309.64 472.88,308.16"/>
    </edge>
    <edge id=":j32_c1" function="crossing" crossingEdges="j32_j22 j22_j32">
        <lane id=":j32_c1_0" index="0" allow="pedestrian" speed="2.78" length="14.00" width="4.00" shape="469.00,327.00 469.00,313.00" outlineShape="467.00,327.00 467.00,313.00 468.59,312.87 469.94,312.46 471.00,311.82 471.00,326.36 469.85,326.72"/>
    </edge>
    <edge id=":j32_w0" function="walkingarea">
        <lane id=":j32_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.92" width="4.00" shape="467.00,327.00 467.00,329.50 481.11,326.86 482.01,324.52 479.34,323.80 477.26,323.82 475.52,324.35 473.87,325.17 472.06,326.03 469.85,326.72"/>
    </edge>
    <edge id=":j32_w1" function="walkingarea">
        <lane id=":j32_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.92" width="4.00" shape="493.66,310.99 492.77,308.66 489.50,306.42 487.00,306.42 487.14,308.26 487.54,309.71 488.22,310.76 489.18,311.41 490.40,311.67 491.90,311.53"/>
    </edge>
    <edge id=":j32_w2" function="walkingarea">
        <lane id=":j32_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.32" width="4.00" shape="473.00,306.42 470.50,306.42 467.00,310.50 467.00,313.00 468.59,312.87 469.94,312.46 471.04,311.79 471.90,310.85 472.51,309.64 472.88,308.16"/>
    </edge>
    <edge id=":rc_ne_0" function="internal">
        <lane id=":rc_ne_0_0" index="0" disallow="pedestrian" speed="4.08" length="2.82" width="3.50" shape="603.00,444.75 603.77,444.64 604.31,444.31 604.64,443.77 604.75,443.00"/>
        <lane id=":rc_ne_0_1" index="1" disallow="pedestrian" speed="6.36" length="8.47" width="3.50" shape="603.00,448.25 605.30,447.92 606.94,446.94 607.92,445.30 608.25,443.00"/>
    </edge>
    <edge id=":rc_nw_0" function="internal">
        <lane id=":rc_nw_0_0" index="0" disallow="pedestrian" speed="4.08" length="2.82" width="3.50" shape="-124.75,443.00 -124.64,443.77 -124.31,444.31 -123.77,444.64 -123.00,444.75"/>
        <lane id=":rc_nw_0_1" index="1" disallow="pedestrian" speed="6.36" length="8.47" width="3.50" shape="-128.25,443.00 -127.92,445.30 -126.94,446.94 -125.30,447.92 -123.00,448.25"/>
    </edge>
    <edge id=":rc_se_0" function="internal">
        <lane id=":rc_se_0_0" index="0" disallow="pedestrian" speed="4.08" length="2.82" width="3.50" shape="604.75,-123.00 604.64,-123.77 604.31,-124.31 603.77,-124.64 603.00,-124.75"/>
        <lane id=":rc_se_0_1" index="1" disallow="pedestrian" speed="6.36" length="8.47" width="3.50" shape="608.25,-123.00 607.92,-125.30 606.94,-126.94 605.30,-127.92 603.00,-128.25"/>
    </edge>
    <edge id=":rc_sw_0" function="internal">
        <lane id=":rc_sw_0_0" index="0" disallow="pedestrian" speed="4.08" length="2.82" width="3.50" shape="-123.00,-124.75 -123.77,-124.64 -124.31,-124.31 -124.64,-123.77 -124.75,-123.00"/>
        <lane id=":rc_sw_0_1" index="1" disallow="pedestrian" speed="6.36" length="8.47" width="3.50" shape="-123.00,-128.25 -125.30,-127.92 -126.94,-126.94 -127.92,-125.30 -128.25,-123.00"/>
    </edge>
    <edge id=":rej30off_0" function="internal">
        <lane id=":rej30off_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="604.75,55.36 604.51,52.86 603.78,50.86 602.56,49.36 600.86,48.36"/>
    </edge>
    <edge id=":rej30off_1" function="internal">
        <lane id=":rej30off_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="604.75,55.36 604.75,45.69"/>
        <lane id=":rej30off_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="608.25,55.36 608.25,45.69"/>
    </edge>
    <edge id=":rej30on_0" function="internal">
        <lane id=":rej30on_0_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="604.75,-45.69 604.75,-55.36"/>
        <lane id=":rej30on_0_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="608.25,-45.69 608.25,-55.36"/>
    </edge>
    <edge id=":rej30on_2" function="internal">
        <lane id=":rej30on_2_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="600.86,-48.36 602.56,-49.36 603.78,-50.86 604.51,-52.86 604.75,-55.36"/>
    </edge>
    <edge id=":rej31off_0" function="internal">
        <lane id=":rej31off_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="604.75,215.36 604.51,212.86 603.78,210.86 602.56,209.36 600.86,208.36"/>
    </edge>
    <edge id=":rej31off_1" function="internal">
        <lane id=":rej31off_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="604.75,215.36 604.75,205.69"/>
        <lane id=":rej31off_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="608.25,215.36 608.25,205.69"/>
    </edge>
    <edge id=":rej31on_0" function="internal">
        <lane id=":rej31on_0_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="604.75,114.31 604.75,104.64"/>
        <lane id=":rej31on_0_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="608.25,114.31 608.25,104.64"/>
    </edge>
    <edge id=":rej31on_2" function="internal">
        <lane id=":rej31on_2_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="600.86,111.64 602.56,110.64 603.78,109.14 604.51,107.14 604.75,104.64"/>
    </edge>
    <edge id=":rej32off_0" function="internal">
        <lane id=":rej32off_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="604.75,375.36 604.51,372.86 603.78,370.86 602.56,369.36 600.86,368.36"/>
    </edge>
    <edge id=":rej32off_1" function="internal">
        <lane id=":rej32off_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="604.75,375.36 604.75,365.69"/>
        <lane id=":rej32off_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="608.25,375.36 608.25,365.69"/>
    </edge>
    <edge id=":rej32on_0" function="internal">
        <lane id=":rej32on_0_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="604.75,274.31 604.75,264.64"/>
        <lane id=":rej32on_0_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="608.25,274.31 608.25,264.64"/>
    </edge>
    <edge id=":rej32on_2" function="internal">
        <lane id=":rej32on_2_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="600.86,271.64 602.56,270.64 603.78,269.14 604.51,267.14 604.75,264.64"/>
    </edge>
    <edge id=":rnj12off_0" function="internal">
        <lane id=":rnj12off_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="104.64,444.75 107.14,444.51 109.14,443.78 110.64,442.56 111.64,440.86"/>
    </edge>
    <edge id=":rnj12off_1" function="internal">
        <lane id=":rnj12off_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="104.64,444.75 114.31,444.75"/>
        <lane id=":rnj12off_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="104.64,448.25 114.31,448.25"/>
    </edge>
    <edge id=":rnj12on_0" function="internal">
        <lane id=":rnj12on_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="208.36,440.86 209.36,442.56 210.86,443.78 212.86,444.51 215.36,444.75"/>
    </edge>
    <edge id=":rnj12on_1" function="internal">
        <lane id=":rnj12on_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="205.69,444.75 215.36,444.75"/>
        <lane id=":rnj12on_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="205.69,448.25 215.36,448.25"/>
    </edge>
    <edge id=":rnj22off_0" function="internal">
        <lane id=":rnj22off_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="264.64,444.75 267.14,444.51 269.14,443.78 270.64,442.56 271.64,440.86"/>
    </edge>
    <edge id=":rnj22off_1" function="internal">
        <lane id=":rnj22off_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="264.64,444.75 274.31,444.75"/>
        <lane id=":rnj22off_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="264.64,448.25 274.31,448.25"/>
    </edge>
    <edge id=":rnj22on_0" function="internal">
        <lane id=":rnj22on_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="368.36,440.86 369.36,442.56 370.86,443.78 372.86,444.51 375.36,444.75"/>
    </edge>
    <edge id=":rnj22on_1" function="internal">
        <lane id=":rnj22on_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="365.69,444.75 375.36,444.75"/>
        <lane id=":rnj22on_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="365.69,448.25 375.36,448.25"/>
    </edge>
    <edge id=":rsj10off_0" function="internal">
        <lane id=":rsj10off_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="215.36,-124.75 212.86,-124.51 210.86,-123.78 209.36,-122.56 208.36,-120.86"/>
    </edge>
    <edge id=":rsj10off_1" function="internal">
        <lane id=":rsj10off_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="215.36,-124.75 205.69,-124.75"/>
        <lane id=":rsj10off_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="215.36,-128.25 205.69,-128.25"/>
    </edge>
    <edge id=":rsj10on_0" function="internal">
        <lane id=":rsj10on_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="111.64,-120.86 110.64,-122.56 109.14,-123.78 107.14,-124.51 104.64,-124.75"/>
    </edge>
    <edge id=":rsj10on_1" function="internal">
        <lane id=":rsj10on_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="114.31,-124.75 104.64,-124.75"/>
        <lane id=":rsj10on_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="114.31,-128.25 104.64,-128.25"/>
    </edge>
    <edge id=":rsj20off_0" function="internal">
        <lane id=":rsj20off_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="375.36,-124.75 372.86,-124.51 370.86,-123.78 369.36,-122.56 368.36,-120.86"/>
    </edge>
    <edge id=":rsj20off_1" function="internal">
        <lane id=":rsj20off_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="375.36,-124.75 365.69,-124.75"/>
        <lane id=":rsj20off_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="375.36,-128.25 365.69,-128.25"/>
    </edge>
    <edge id=":rsj20on_0" function="internal">
        <lane id=":rsj20on_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="271.64,-120.86 270.64,-122.56 269.14,-123.78 267.14,-124.51 264.64,-124.75"/>
    </edge>
    <edge id=":rsj20on_1" function="internal">
        <lane id=":rsj20on_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="274.31,-124.75 264.64,-124.75"/>
        <lane id=":rsj20on_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="274.31,-128.25 264.64,-128.25"/>
    </edge>
    <edge id=":rwj00off_0" function="internal">
        <lane id=":rwj00off_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="-124.75,-55.36 -124.51,-52.86 -123.78,-50.86 -122.56,-49.36 -120.86,-48.36"/>
    </edge>
    <edge id=":rwj00off_1" function="internal">
        <lane id=":rwj00off_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="-124.75,-55.36 -124.75,-45.69"/>
        <lane id=":rwj00off_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="-128.25,-55.36 -128.25,-45.69"/>
    </edge>
    <edge id=":rwj00on_0" function="internal">
        <lane id=":rwj00on_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="-120.86,48.36 -122.56,49.36 -123.78,50.86 -124.51,52.86 -124.75,55.36"/>
    </edge>
    <edge id=":rwj00on_1" function="internal">
        <lane id=":rwj00on_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="-124.75,45.69 -124.75,55.36"/>
        <lane id=":rwj00on_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="-128.25,45.69 -128.25,55.36"/>
    </edge>
    <edge id=":rwj01off_0" function="internal">
        <lane id=":rwj01off_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="-124.75,104.64 -124.51,107.14 -123.78,109.14 -122.56,110.64 -120.86,111.64"/>
    </edge>
    <edge id=":rwj01off_1" function="internal">
        <lane id=":rwj01off_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="-124.75,104.64 -124.75,114.31"/>
        <lane id=":rwj01off_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="-128.25,104.64 -128.25,114.31"/>
    </edge>
    <edge id=":rwj01on_0" function="internal">
        <lane id=":rwj01on_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="-120.86,208.36 -122.56,209.36 -123.78,210.86 -124.51,212.86 -124.75,215.36"/>
    </edge>
    <edge id=":rwj01on_1" function="internal">
        <lane id=":rwj01on_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="-124.75,205.69 -124.75,215.36"/>
        <lane id=":rwj01on_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="-128.25,205.69 -128.25,215.36"/>
    </edge>
    <edge id=":rwj02off_0" function="internal">
        <lane id=":rwj02off_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="-124.75,264.64 -124.51,267.14 -123.78,269.14 -122.56,270.64 -120.86,271.64"/>
    </edge>
    <edge id=":rwj02off_1" function="internal">
        <lane id=":rwj02off_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="-124.75,264.64 -124.75,274.31"/>
        <lane id=":rwj02off_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="-128.25,264.64 -128.25,274.31"/>
    </edge>
    <edge id=":rwj02on_0" function="internal">
        <lane id=":rwj02on_0_0" index="0" disallow="pedestrian" speed="7.40" length="8.54" width="3.50" shape="-120.86,368.36 -122.56,369.36 -123.78,370.86 -124.51,372.86 -124.75,375.36"/>
    </edge>
    <edge id=":rwj02on_1" function="internal">
        <lane id=":rwj02on_1_0" index="0" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="-124.75,365.69 -124.75,375.36"/>
        <lane id=":rwj02on_1_1" index="1" disallow="pedestrian" speed="16.67" length="9.67" width="3.50" shape="-128.25,365.69 -128.25,375.36"/>
    </edge>

    <edge id="j00_j01" from="j00" to="j01" priority="3" type="arterial">
        <lane id="j00_j01_0" index="0" allow="pedestrian" speed="13.89" length="129.92" width="2.50" shape="8.25,13.58 8.25,143.50"/>
        <lane id="j00_j01_1" index="1" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="5.25,13.58 5.25,143.50"/>
        <lane id="j00_j01_2" index="2" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="1.75,13.58 1.75,143.50"/>
    </edge>
    <edge id="j00_j10" from="j00" to="j10" priority="3" type="arterial">
        <lane id="j00_j10_0" index="0" allow="pedestrian" speed="13.89" length="133.42" width="2.50" shape="13.00,-8.25 146.42,-8.25"/>
        <lane id="j00_j10_1" index="1" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="13.00,-5.25 146.42,-5.25"/>
        <lane id="j00_j10_2" index="2" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="13.00,-1.75 146.42,-1.75"/>
    </edge>
    <edge id="j00_rwj00on" from="j00" to="rwj00on" priority="1" type="ramp">
        <lane id="j00_rwj00on_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="-13.22,10.17 -119.78,51.16"/>
        <lane id="j00_rwj00on_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="-14.29,7.37 -120.86,48.36"/>
    </edge>
    <edge id="j01_j00" from="j01" to="j00" priority="3" type="arterial">
        <lane id="j01_j00_0" index="0" allow="pedestrian" speed="13.89" length="129.92" width="2.50" shape="-8.25,143.50 -8.25,13.58"/>
        <lane id="j01_j00_1" index="1" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="-5.25,143.50 -5.25,13.58"/>
        <lane id="j01_j00_2" index="2" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="-1.75,143.50 -1.75,13.58"/>
    </edge>
    <edge id="j01_j02" from="j01" to="j02" priority="3" type="arterial">
        <lane id="j01_j02_0" index="0" allow="pedestrian" speed="13.89" length="129.92" width="2.50" shape="8.25,176.50 8.25,306.42"/>
        <lane id="j01_j02_1" index="1" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="5.25,176.50 5.25,306.42"/>
        <lane id="j01_j02_2" index="2" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="1.75,176.50 1.75,306.42"/>
    </edge>
    <edge id="j01_j11" from="j01" to="j11" priority="3" type="arterial">
        <lane id="j01_j11_0" index="0" allow="pedestrian" speed="13.89" length="134.00" width="2.50" shape="13.00,148.25 147.00,148.25"/>
        <lane id="j01_j11_1" index="1" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="13.00,151.25 147.00,151.25"/>
        <lane id="j01_j11_2" index="2" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="13.00,154.75 147.00,154.75"/>
        <lane id="j01_j11_3" index="3" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="13.00,158.25 147.00,158.25"/>
    </edge>
    <edge id="j01_rwj01on" from="j01" to="rwj01on" priority="1" type="ramp">
        <lane id="j01_rwj01on_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="-13.22,170.17 -119.78,211.16"/>
        <lane id="j01_rwj01on_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="-14.29,167.37 -120.86,208.36"/>
    </edge>
    <edge id="j02_j01" from="j02" to="j01" priority="3" type="arterial">
        <lane id="j02_j01_0" index="0" allow="pedestrian" speed="13.89" length="129.92" width="2.50" shape="-8.25,306.42 -8.25,176.50"/>
        <lane id="j02_j01_1" index="1" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="-5.25,306.42 -5.25,176.50"/>
        <lane id="j02_j01_2" index="2" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="-1.75,306.42 -1.75,176.50"/>
    </edge>
    <edge id="j02_j12" from="j02" to="j12" priority="3" type="arterial">
        <lane id="j02_j12_0" index="0" allow="pedestrian" speed="13.89" length="133.42" width="2.50" shape="13.00,311.75 146.42,311.75"/>
        <lane id="j02_j12_1" index="1" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="13.00,314.75 146.42,314.75"/>
        <lane id="j02_j12_2" index="2" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="13.00,318.25 146.42,318.25"/>
    </edge>
    <edge id="j02_rwj02on" from="j02" to="rwj02on" priority="1" type="ramp">
        <lane id="j02_rwj02on_0" index="0" allow="pedestrian" speed="11.11" length="126.66" width="2.50" shape="-1.56,325.69 -119.78,371.16"/>
        <lane id="j02_rwj02on_1" index="1" disallow="pedestrian" speed="11.11" length="126.66" width="3.50" shape="-2.64,322.89 -120.86,368.36"/>
    </edge>
    <edge id="j10_j00" from="j10" to="j00" priority="3" type="arterial">
        <lane id="j10_j00_0" index="0" allow="pedestrian" speed="13.89" length="133.42" width="2.50" shape="146.42,8.25 13.00,8.25"/>
        <lane id="j10_j00_1" index="1" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="146.42,5.25 13.00,5.25"/>
        <lane id="j10_j00_2" index="2" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="146.42,1.75 13.00,1.75"/>
    </edge>
    <edge id="j10_j11" from="j10" to="j11" priority="3" type="arterial">
        <lane id="j10_j11_0" index="0" allow="pedestrian" speed="13.89" length="130.50" width="2.50" shape="168.25,13.00 168.25,143.50"/>
        <lane id="j10_j11_1" index="1" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="165.25,13.00 165.25,143.50"/>
        <lane id="j10_j11_2" index="2" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="161.75,13.00 161.75,143.50"/>
    </edge>
    <edge id="j10_j20" from="j10" to="j20" priority="3" type="arterial">
        <lane id="j10_j20_0" index="0" allow="pedestrian" speed="13.89" length="132.84" width="2.50" shape="173.58,-8.25 306.42,-8.25"/>
        <lane id="j10_j20_1" index="1" disallow="pedestrian" speed="13.89" length="132.84" width="3.50" shape="173.58,-5.25 306.42,-5.25"/>
        <lane id="j10_j20_2" index="2" disallow="pedestrian" speed="13.89" length="132.84" width="3.50" shape="173.58,-1.75 306.42,-1.75"/>
    </edge>
    <edge id="j10_rsj10on" from="j10" to="rsj10on" priority="1" type="ramp">
        <lane id="j10_rsj10on_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="149.83,-13.22 108.84,-119.78"/>
        <lane id="j10_rsj10on_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="152.63,-14.29 111.64,-120.86"/>
    </edge>
    <edge id="j11_j01" from="j11" to="j01" priority="3" type="arterial">
        <lane id="j11_j01_0" index="0" allow="pedestrian" speed="13.89" length="134.00" width="2.50" shape="147.00,171.75 13.00,171.75"/>
        <lane id="j11_j01_1" index="1" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="147.00,168.75 13.00,168.75"/>
        <lane id="j11_j01_2" index="2" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="147.00,165.25 13.00,165.25"/>
        <lane id="j11_j01_3" index="3" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="147.00,161.75 13.00,161.75"/>
    </edge>
    <edge id="j11_j10" from="j11" to="j10" priority="3" type="arterial">
        <lane id="j11_j10_0" index="0" allow="pedestrian" speed="13.89" length="130.50" width="2.50" shape="151.75,143.50 151.75,13.00"/>
        <lane id="j11_j10_1" index="1" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="154.75,143.50 154.75,13.00"/>
        <lane id="j11_j10_2" index="2" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="158.25,143.50 158.25,13.00"/>
    </edge>
    <edge id="j11_j12" from="j11" to="j12" priority="3" type="arterial">
        <lane id="j11_j12_0" index="0" allow="pedestrian" speed="13.89" length="130.50" width="2.50" shape="168.25,176.50 168.25,307.00"/>
        <lane id="j11_j12_1" index="1" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="165.25,176.50 165.25,307.00"/>
        <lane id="j11_j12_2" index="2" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="161.75,176.50 161.75,307.00"/>
    </edge>
    <edge id="j11_j21" from="j11" to="j21" priority="3" type="arterial">
        <lane id="j11_j21_0" index="0" allow="pedestrian" speed="13.89" length="134.00" width="2.50" shape="173.00,148.25 307.00,148.25"/>
        <lane id="j11_j21_1" index="1" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="173.00,151.25 307.00,151.25"/>
        <lane id="j11_j21_2" index="2" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="173.00,154.75 307.00,154.75"/>
        <lane id="j11_j21_3" index="3" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="173.00,158.25 307.00,158.25"/>
    </edge>
    <edge id="j12_j02" from="j12" to="j02" priority="3" type="arterial">
        <lane id="j12_j02_0" index="0" allow="pedestrian" speed="13.89" length="133.42" width="2.50" shape="146.42,328.25 13.00,328.25"/>
        <lane id="j12_j02_1" index="1" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="146.42,325.25 13.00,325.25"/>
        <lane id="j12_j02_2" index="2" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="146.42,321.75 13.00,321.75"/>
    </edge>
    <edge id="j12_j11" from="j12" to="j11" priority="3" type="arterial">
        <lane id="j12_j11_0" index="0" allow="pedestrian" speed="13.89" length="130.50" width="2.50" shape="151.75,307.00 151.75,176.50"/>
        <lane id="j12_j11_1" index="1" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="154.75,307.00 154.75,176.50"/>
        <lane id="j12_j11_2" index="2" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="158.25,307.00 158.25,176.50"/>
    </edge>
    <edge id="j12_j22" from="j12" to="j22" priority="3" type="arterial">
        <lane id="j12_j22_0" index="0" allow="pedestrian" speed="13.89" length="132.84" width="2.50" shape="173.58,311.75 306.42,311.75"/>
        <lane id="j12_j22_1" index="1" disallow="pedestrian" speed="13.89" length="132.84" width="3.50" shape="173.58,314.75 306.42,314.75"/>
        <lane id="j12_j22_2" index="2" disallow="pedestrian" speed="13.89" length="132.84" width="3.50" shape="173.58,318.25 306.42,318.25"/>
    </edge>
    <edge id="j12_rnj12on" from="j12" to="rnj12on" priority="1" type="ramp">
        <lane id="j12_rnj12on_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="170.17,333.22 211.16,439.78"/>
        <lane id="j12_rnj12on_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="167.37,334.29 208.36,440.86"/>
    </edge>
    <edge id="j20_j10" from="j20" to="j10" priority="3" type="arterial">
        <lane id="j20_j10_0" index="0" allow="pedestrian" speed="13.89" length="132.84" width="2.50" shape="306.42,8.25 173.58,8.25"/>
        <lane id="j20_j10_1" index="1" disallow="pedestrian" speed="13.89" length="132.84" width="3.50" shape="306.42,5.25 173.58,5.25"/>
        <lane id="j20_j10_2" index="2" disallow="pedestrian" speed="13.89" length="132.84" width="3.50" shape="306.42,1.75 173.58,1.75"/>
    </edge>
    <edge id="j20_j21" from="j20" to="j21" priority="3" type="arterial">
        <lane id="j20_j21_0" index="0" allow="pedestrian" speed="13.89" length="130.50" width="2.50" shape="328.25,13.00 328.25,143.50"/>
        <lane id="j20_j21_1" index="1" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="325.25,13.00 325.25,143.50"/>
        <lane id="j20_j21_2" index="2" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="321.75,13.00 321.75,143.50"/>
    </edge>
    <edge id="j20_j30" from="j20" to="j30" priority="3" type="arterial">
        <lane id="j20_j30_0" index="0" allow="pedestrian" speed="13.89" length="133.42" width="2.50" shape="333.58,-8.25 467.00,-8.25"/>
        <lane id="j20_j30_1" index="1" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="333.58,-5.25 467.00,-5.25"/>
        <lane id="j20_j30_2" index="2" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="333.58,-1.75 467.00,-1.75"/>
    </edge>
    <edge id="j20_rsj20on" from="j20" to="rsj20on" priority="1" type="ramp">
        <lane id="j20_rsj20on_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="309.83,-13.22 268.84,-119.78"/>
        <lane id="j20_rsj20on_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="312.63,-14.29 271.64,-120.86"/>
    </edge>
    <edge id="j21_j11" from="j21" to="j11" priority="3" type="arterial">
        <lane id="j21_j11_0" index="0" allow="pedestrian" speed="13.89" length="134.00" width="2.50" shape="307.00,171.75 173.00,171.75"/>
        <lane id="j21_j11_1" index="1" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="307.00,168.75 173.00,168.75"/>
        <lane id="j21_j11_2" index="2" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="307.00,165.25 173.00,165.25"/>
        <lane id="j21_j11_3" index="3" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="307.00,161.75 173.00,161.75"/>
    </edge>
    <edge id="j21_j20" from="j21" to="j20" priority="3" type="arterial">
        <lane id="j21_j20_0" index="0" allow="pedestrian" speed="13.89" length="130.50" width="2.50" shape="311.75,143.50 311.75,13.00"/>
        <lane id="j21_j20_1" index="1" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="314.75,143.50 314.75,13.00"/>
        <lane id="j21_j20_2" index="2" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="318.25,143.50 318.25,13.00"/>
    </edge>
    <edge id="j21_j22" from="j21" to="j22" priority="3" type="arterial">
        <lane id="j21_j22_0" index="0" allow="pedestrian" speed="13.89" length="130.50" width="2.50" shape="328.25,176.50 328.25,307.00"/>
        <lane id="j21_j22_1" index="1" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="325.25,176.50 325.25,307.00"/>
        <lane id="j21_j22_2" index="2" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="321.75,176.50 321.75,307.00"/>
    </edge>
    <edge id="j21_j31" from="j21" to="j31" priority="3" type="arterial">
        <lane id="j21_j31_0" index="0" allow="pedestrian" speed="13.89" length="134.00" width="2.50" shape="333.00,148.25 467.00,148.25"/>
        <lane id="j21_j31_1" index="1" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="333.00,151.25 467.00,151.25"/>
        <lane id="j21_j31_2" index="2" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="333.00,154.75 467.00,154.75"/>
        <lane id="j21_j31_3" index="3" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="333.00,158.25 467.00,158.25"/>
    </edge>
    <edge id="j22_j12" from="j22" to="j12" priority="3" type="arterial">
        <lane id="j22_j12_0" index="0" allow="pedestrian" speed="13.89" length="132.84" width="2.50" shape="306.42,328.25 173.58,328.25"/>
        <lane id="j22_j12_1" index="1" disallow="pedestrian" speed="13.89" length="132.84" width="3.50" shape="306.42,325.25 173.58,325.25"/>
        <lane id="j22_j12_2" index="2" disallow="pedestrian" speed="13.89" length="132.84" width="3.50" shape="306.42,321.75 173.58,321.75"/>
    </edge>
    <edge id="j22_j21" from="j22" to="j21" priority="3" type="arterial">
        <lane id="j22_j21_0" index="0" allow="pedestrian" speed="13.89" length="130.50" width="2.50" shape="311.75,307.00 311.75,176.50"/>
        <lane id="j22_j21_1" index="1" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="314.75,307.00 314.75,176.50"/>
        <lane id="j22_j21_2" index="2" disallow="pedestrian" speed="13.89" length="130.50" width="3.50" shape="318.25,307.00 318.25,176.50"/>
    </edge>
    <edge id="j22_j32" from="j22" to="j32" priority="3" type="arterial">
        <lane id="j22_j32_0" index="0" allow="pedestrian" speed="13.89" length="133.42" width="2.50" shape="333.58,311.75 467.00,311.75"/>
        <lane id="j22_j32_1" index="1" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="333.58,314.75 467.00,314.75"/>
        <lane id="j22_j32_2" index="2" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="333.58,318.25 467.00,318.25"/>
    </edge>
    <edge id="j22_rnj22on" from="j22" to="rnj22on" priority="1" type="ramp">
        <lane id="j22_rnj22on_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="330.17,333.22 371.16,439.78"/>
        <lane id="j22_rnj22on_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="327.37,334.29 368.36,440.86"/>
    </edge>
    <edge id="j30_j20" from="j30" to="j20" priority="3" type="arterial">
        <lane id="j30_j20_0" index="0" allow="pedestrian" speed="13.89" length="133.42" width="2.50" shape="467.00,8.25 333.58,8.25"/>
        <lane id="j30_j20_1" index="1" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="467.00,5.25 333.58,5.25"/>
        <lane id="j30_j20_2" index="2" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="467.00,1.75 333.58,1.75"/>
    </edge>
    <edge id="j30_j31" from="j30" to="j31" priority="3" type="arterial">
        <lane id="j30_j31_0" index="0" allow="pedestrian" speed="13.89" length="129.92" width="2.50" shape="488.25,13.58 488.25,143.50"/>
        <lane id="j30_j31_1" index="1" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="485.25,13.58 485.25,143.50"/>
        <lane id="j30_j31_2" index="2" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="481.75,13.58 481.75,143.50"/>
    </edge>
    <edge id="j30_rej30on" from="j30" to="rej30on" priority="1" type="ramp">
        <lane id="j30_rej30on_0" index="0" allow="pedestrian" speed="11.11" length="126.66" width="2.50" shape="481.56,-5.69 599.78,-51.16"/>
        <lane id="j30_rej30on_1" index="1" disallow="pedestrian" speed="11.11" length="126.66" width="3.50" shape="482.64,-2.89 600.86,-48.36"/>
    </edge>
    <edge id="j31_j21" from="j31" to="j21" priority="3" type="arterial">
        <lane id="j31_j21_0" index="0" allow="pedestrian" speed="13.89" length="134.00" width="2.50" shape="467.00,171.75 333.00,171.75"/>
        <lane id="j31_j21_1" index="1" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="467.00,168.75 333.00,168.75"/>
        <lane id="j31_j21_2" index="2" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="467.00,165.25 333.00,165.25"/>
        <lane id="j31_j21_3" index="3" disallow="pedestrian" speed="13.89" length="134.00" width="3.50" shape="467.00,161.75 333.00,161.75"/>
    </edge>
    <edge id="j31_j30" from="j31" to="j30" priority="3" type="arterial">
        <lane id="j31_j30_0" index="0" allow="pedestrian" speed="13.89" length="129.92" width="2.50" shape="471.75,143.50 471.75,13.58"/>
        <lane id="j31_j30_1" index="1" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="474.75,143.50 474.75,13.58"/>
        <lane id="j31_j30_2" index="2" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="478.25,143.50 478.25,13.58"/>
    </edge>
    <edge id="j31_j32" from="j31" to="j32" priority="3" type="arterial">
        <lane id="j31_j32_0" index="0" allow="pedestrian" speed="13.89" length="129.92" width="2.50" shape="488.25,176.50 488.25,306.42"/>
        <lane id="j31_j32_1" index="1" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="485.25,176.50 485.25,306.42"/>
        <lane id="j31_j32_2" index="2" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="481.75,176.50 481.75,306.42"/>
    </edge>
    <edge id="j31_rej31on" from="j31" to="rej31on" priority="1" type="ramp">
        <lane id="j31_rej31on_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="493.22,149.83 599.78,108.84"/>
        <lane id="j31_rej31on_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="494.29,152.63 600.86,111.64"/>
    </edge>
    <edge id="j32_j22" from="j32" to="j22" priority="3" type="arterial">
        <lane id="j32_j22_0" index="0" allow="pedestrian" speed="13.89" length="133.42" width="2.50" shape="467.00,328.25 333.58,328.25"/>
        <lane id="j32_j22_1" index="1" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="467.00,325.25 333.58,325.25"/>
        <lane id="j32_j22_2" index="2" disallow="pedestrian" speed="13.89" length="133.42" width="3.50" shape="467.00,321.75 333.58,321.75"/>
    </edge>
    <edge id="j32_j31" from="j32" to="j31" priority="3" type="arterial">
        <lane id="j32_j31_0" index="0" allow="pedestrian" speed="13.89" length="129.92" width="2.50" shape="471.75,306.42 471.75,176.50"/>
        <lane id="j32_j31_1" index="1" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="474.75,306.42 474.75,176.50"/>
        <lane id="j32_j31_2" index="2" disallow="pedestrian" speed="13.89" length="129.92" width="3.50" shape="478.25,306.42 478.25,176.50"/>
    </edge>
    <edge id="j32_rej32on" from="j32" to="rej32on" priority="1" type="ramp">
        <lane id="j32_rej32on_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="493.22,309.83 599.78,268.84"/>
        <lane id="j32_rej32on_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="494.29,312.63 600.86,271.64"/>
    </edge>
    <edge id="rc_ne_rej32off" from="rc_ne" to="rej32off" priority="5" type="ring">
        <lane id="rc_ne_rej32off_0" index="0" disallow="pedestrian" speed="16.67" length="67.64" width="3.50" shape="604.75,443.00 604.75,375.36"/>
        <lane id="rc_ne_rej32off_1" index="1" disallow="pedestrian" speed="16.67" length="67.64" width="3.50" shape="608.25,443.00 608.25,375.36"/>
    </edge>
    <edge id="rc_nw_rnj12off" from="rc_nw" to="rnj12off" priority="5" type="ring">
        <lane id="rc_nw_rnj12off_0" index="0" disallow="pedestrian" speed="16.67" length="227.64" width="3.50" shape="-123.00,444.75 104.64,444.75"/>
        <lane id="rc_nw_rnj12off_1" index="1" disallow="pedestrian" speed="16.67" length="227.64" width="3.50" shape="-123.00,448.25 104.64,448.25"/>
    </edge>
    <edge id="rc_se_rsj20off" from="rc_se" to="rsj20off" priority="5" type="ring">
        <lane id="rc_se_rsj20off_0" index="0" disallow="pedestrian" speed="16.67" length="227.64" width="3.50" shape="603.00,-124.75 375.36,-124.75"/>
        <lane id="rc_se_rsj20off_1" index="1" disallow="pedestrian" speed="16.67" length="227.64" width="3.50" shape="603.00,-128.25 375.36,-128.25"/>
    </edge>
    <edge id="rc_sw_rwj00off" from="rc_sw" to="rwj00off" priority="5" type="ring">
        <lane id="rc_sw_rwj00off_0" index="0" disallow="pedestrian" speed="16.67" length="67.64" width="3.50" shape="-124.75,-123.00 -124.75,-55.36"/>
        <lane id="rc_sw_rwj00off_1" index="1" disallow="pedestrian" speed="16.67" length="67.64" width="3.50" shape="-128.25,-123.00 -128.25,-55.36"/>
    </edge>
    <edge id="rej30off_j30" from="rej30off" to="j30" priority="1" type="ramp">
        <lane id="rej30off_j30_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="599.78,51.16 493.22,10.17"/>
        <lane id="rej30off_j30_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="600.86,48.36 494.29,7.37"/>
    </edge>
    <edge id="rej30off_rej30on" from="rej30off" to="rej30on" priority="5" type="ring">
        <lane id="rej30off_rej30on_0" index="0" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="604.75,45.69 604.75,-45.69"/>
        <lane id="rej30off_rej30on_1" index="1" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="608.25,45.69 608.25,-45.69"/>
    </edge>
    <edge id="rej30on_rc_se" from="rej30on" to="rc_se" priority="5" type="ring">
        <lane id="rej30on_rc_se_0" index="0" disallow="pedestrian" speed="16.67" length="67.64" width="3.50" shape="604.75,-55.36 604.75,-123.00"/>
        <lane id="rej30on_rc_se_1" index="1" disallow="pedestrian" speed="16.67" length="67.64" width="3.50" shape="608.25,-55.36 608.25,-123.00"/>
    </edge>
    <edge id="rej31off_j31" from="rej31off" to="j31" priority="1" type="ramp">
        <lane id="rej31off_j31_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="599.78,211.16 493.22,170.17"/>
        <lane id="rej31off_j31_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="600.86,208.36 494.29,167.37"/>
    </edge>
    <edge id="rej31off_rej31on" from="rej31off" to="rej31on" priority="5" type="ring">
        <lane id="rej31off_rej31on_0" index="0" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="604.75,205.69 604.75,114.31"/>
        <lane id="rej31off_rej31on_1" index="1" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="608.25,205.69 608.25,114.31"/>
    </edge>
    <edge id="rej31on_rej30off" from="rej31on" to="rej30off" priority="5" type="ring">
        <lane id="rej31on_rej30off_0" index="0" disallow="pedestrian" speed="16.67" length="49.29" width="3.50" shape="604.75,104.64 604.75,55.36"/>
        <lane id="rej31on_rej30off_1" index="1" disallow="pedestrian" speed="16.67" length="49.29" width="3.50" shape="608.25,104.64 608.25,55.36"/>
    </edge>
    <edge id="rej32off_j32" from="rej32off" to="j32" priority="1" type="ramp">
        <lane id="rej32off_j32_0" index="0" allow="pedestrian" speed="11.11" length="126.66" width="2.50" shape="599.78,371.16 481.56,325.69"/>
        <lane id="rej32off_j32_1" index="1" disallow="pedestrian" speed="11.11" length="126.66" width="3.50" shape="600.86,368.36 482.64,322.89"/>
    </edge>
    <edge id="rej32off_rej32on" from="rej32off" to="rej32on" priority="5" type="ring">
        <lane id="rej32off_rej32on_0" index="0" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="604.75,365.69 604.75,274.31"/>
        <lane id="rej32off_rej32on_1" index="1" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="608.25,365.69 608.25,274.31"/>
    </edge>
    <edge id="rej32on_rej31off" from="rej32on" to="rej31off" priority="5" type="ring">
        <lane id="rej32on_rej31off_0" index="0" disallow="pedestrian" speed="16.67" length="49.29" width="3.50" shape="604.75,264.64 604.75,215.36"/>
        <lane id="rej32on_rej31off_1" index="1" disallow="pedestrian" speed="16.67" length="49.29" width="3.50" shape="608.25,264.64 608.25,215.36"/>
    </edge>
    <edge id="rnj12off_j12" from="rnj12off" to="j12" priority="1" type="ramp">
        <lane id="rnj12off_j12_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="108.84,439.78 149.83,333.22"/>
        <lane id="rnj12off_j12_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="111.64,440.86 152.63,334.29"/>
    </edge>
    <edge id="rnj12off_rnj12on" from="rnj12off" to="rnj12on" priority="5" type="ring">
        <lane id="rnj12off_rnj12on_0" index="0" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="114.31,444.75 205.69,444.75"/>
        <lane id="rnj12off_rnj12on_1" index="1" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="114.31,448.25 205.69,448.25"/>
    </edge>
    <edge id="rnj12on_rnj22off" from="rnj12on" to="rnj22off" priority="5" type="ring">
        <lane id="rnj12on_rnj22off_0" index="0" disallow="pedestrian" speed="16.67" length="49.29" width="3.50" shape="215.36,444.75 264.64,444.75"/>
        <lane id="rnj12on_rnj22off_1" index="1" disallow="pedestrian" speed="16.67" length="49.29" width="3.50" shape="215.36,448.25 264.64,448.25"/>
    </edge>
    <edge id="rnj22off_j22" from="rnj22off" to="j22" priority="1" type="ramp">
        <lane id="rnj22off_j22_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="268.84,439.78 309.83,333.22"/>
        <lane id="rnj22off_j22_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="271.64,440.86 312.63,334.29"/>
    </edge>
    <edge id="rnj22off_rnj22on" from="rnj22off" to="rnj22on" priority="5" type="ring">
        <lane id="rnj22off_rnj22on_0" index="0" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="274.31,444.75 365.69,444.75"/>
        <lane id="rnj22off_rnj22on_1" index="1" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="274.31,448.25 365.69,448.25"/>
    </edge>
    <edge id="rnj22on_rc_ne" from="rnj22on" to="rc_ne" priority="5" type="ring">
        <lane id="rnj22on_rc_ne_0" index="0" disallow="pedestrian" speed="16.67" length="227.64" width="3.50" shape="375.36,444.75 603.00,444.75"/>
        <lane id="rnj22on_rc_ne_1" index="1" disallow="pedestrian" speed="16.67" length="227.64" width="3.50" shape="375.36,448.25 603.00,448.25"/>
    </edge>
    <edge id="rsj10off_j10" from="rsj10off" to="j10" priority="1" type="ramp">
        <lane id="rsj10off_j10_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="211.16,-119.78 170.17,-13.22"/>
        <lane id="rsj10off_j10_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="208.36,-120.86 167.37,-14.29"/>
    </edge>
    <edge id="rsj10off_rsj10on" from="rsj10off" to="rsj10on" priority="5" type="ring">
        <lane id="rsj10off_rsj10on_0" index="0" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="205.69,-124.75 114.31,-124.75"/>
        <lane id="rsj10off_rsj10on_1" index="1" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="205.69,-128.25 114.31,-128.25"/>
    </edge>
    <edge id="rsj10on_rc_sw" from="rsj10on" to="rc_sw" priority="5" type="ring">
        <lane id="rsj10on_rc_sw_0" index="0" disallow="pedestrian" speed="16.67" length="227.64" width="3.50" shape="104.64,-124.75 -123.00,-124.75"/>
        <lane id="rsj10on_rc_sw_1" index="1" disallow="pedestrian" speed="16.67" length="227.64" width="3.50" shape="104.64,-128.25 -123.00,-128.25"/>
    </edge>
    <edge id="rsj20off_j20" from="rsj20off" to="j20" priority="1" type="ramp">
        <lane id="rsj20off_j20_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="371.16,-119.78 330.17,-13.22"/>
        <lane id="rsj20off_j20_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="368.36,-120.86 327.37,-14.29"/>
    </edge>
    <edge id="rsj20off_rsj20on" from="rsj20off" to="rsj20on" priority="5" type="ring">
        <lane id="rsj20off_rsj20on_0" index="0" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="365.69,-124.75 274.31,-124.75"/>
        <lane id="rsj20off_rsj20on_1" index="1" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="365.69,-128.25 274.31,-128.25"/>
    </edge>
    <edge id="rsj20on_rsj10off" from="rsj20on" to="rsj10off" priority="5" type="ring">
        <lane id="rsj20on_rsj10off_0" index="0" disallow="pedestrian" speed="16.67" length="49.29" width="3.50" shape="264.64,-124.75 215.36,-124.75"/>
        <lane id="rsj20on_rsj10off_1" index="1" disallow="pedestrian" speed="16.67" length="49.29" width="3.50" shape="264.64,-128.25 215.36,-128.25"/>
    </edge>
    <edge id="rwj00off_j00" from="rwj00off" to="j00" priority="1" type="ramp">
        <lane id="rwj00off_j00_0" index="0" allow="pedestrian" speed="11.11" length="126.66" width="2.50" shape="-119.78,-51.16 -1.56,-5.69"/>
        <lane id="rwj00off_j00_1" index="1" disallow="pedestrian" speed="11.11" length="126.66" width="3.50" shape="-120.86,-48.36 -2.64,-2.89"/>
    </edge>
    <edge id="rwj00off_rwj00on" from="rwj00off" to="rwj00on" priority="5" type="ring">
        <lane id="rwj00off_rwj00on_0" index="0" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="-124.75,-45.69 -124.75,45.69"/>
        <lane id="rwj00off_rwj00on_1" index="1" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="-128.25,-45.69 -128.25,45.69"/>
    </edge>
    <edge id="rwj00on_rwj01off" from="rwj00on" to="rwj01off" priority="5" type="ring">
        <lane id="rwj00on_rwj01off_0" index="0" disallow="pedestrian" speed="16.67" length="49.29" width="3.50" shape="-124.75,55.36 -124.75,104.64"/>
        <lane id="rwj00on_rwj01off_1" index="1" disallow="pedestrian" speed="16.67" length="49.29" width="3.50" shape="-128.25,55.36 -128.25,104.64"/>
    </edge>
    <edge id="rwj01off_j01" from="rwj01off" to="j01" priority="1" type="ramp">
        <lane id="rwj01off_j01_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="-119.78,108.84 -13.22,149.83"/>
        <lane id="rwj01off_j01_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="-120.86,111.64 -14.29,152.63"/>
    </edge>
    <edge id="rwj01off_rwj01on" from="rwj01off" to="rwj01on" priority="5" type="ring">
        <lane id="rwj01off_rwj01on_0" index="0" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="-124.75,114.31 -124.75,205.69"/>
        <lane id="rwj01off_rwj01on_1" index="1" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="-128.25,114.31 -128.25,205.69"/>
    </edge>
    <edge id="rwj01on_rwj02off" from="rwj01on" to="rwj02off" priority="5" type="ring">
        <lane id="rwj01on_rwj02off_0" index="0" disallow="pedestrian" speed="16.67" length="49.29" width="3.50" shape="-124.75,215.36 -124.75,264.64"/>
        <lane id="rwj01on_rwj02off_1" index="1" disallow="pedestrian" speed="16.67" length="49.29" width="3.50" shape="-128.25,215.36 -128.25,264.64"/>
    </edge>
    <edge id="rwj02off_j02" from="rwj02off" to="j02" priority="1" type="ramp">
        <lane id="rwj02off_j02_0" index="0" allow="pedestrian" speed="11.11" length="114.18" width="2.50" shape="-119.78,268.84 -13.22,309.83"/>
        <lane id="rwj02off_j02_1" index="1" disallow="pedestrian" speed="11.11" length="114.18" width="3.50" shape="-120.86,271.64 -14.29,312.63"/>
    </edge>
    <edge id="rwj02off_rwj02on" from="rwj02off" to="rwj02on" priority="5" type="ring">
        <lane id="rwj02off_rwj02on_0" index="0" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="-124.75,274.31 -124.75,365.69"/>
        <lane id="rwj02off_rwj02on_1" index="1" disallow="pedestrian" speed="16.67" length="91.37" width="3.50" shape="-128.25,274.31 -128.25,365.69"/>
    </edge>
    <edge id="rwj02on_rc_nw" from="rwj02on" to="rc_nw" priority="5" type="ring">
        <lane id="rwj02on_rc_nw_0" index="0" disallow="pedestrian" speed="16.67" length="67.64" width="3.50" shape="-124.75,375.36 -124.75,443.00"/>
        <lane id="rwj02on_rc_nw_1" index="1" disallow="pedestrian" speed="16.67" length="67.64" width="3.50" shape="-128.25,375.36 -128.25,443.00"/>
    </edge>

    <tlLogic id="j00" type="static" programID="0" offset="0">
        <phase duration="17" state="rrGGGGggrr"/>
        <phase duration="3"  state="rryyGGggrr"/>
        <phase duration="6"  state="rrrrGGGGrr"/>
        <phase duration="3"  state="rrrryyyyrr"/>
        <phase duration="13" state="GgrrrrrrrG"/>
        <phase duration="5"  state="Ggrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrGG"/>
        <phase duration="5"  state="rrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j01" type="static" programID="0" offset="0">
        <phase duration="12" state="GGGgrrrgGGgrrrrrrrGr"/>
        <phase duration="5"  state="GGGgrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrrrr"/>
        <phase duration="13" state="rrrrGGgrrrrgGGGggrrG"/>
        <phase duration="5"  state="rrrrGGgrrrrgGGGggrrr"/>
        <phase duration="3"  state="rrrryygrrrryyyyggrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrrrGGrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrrrryyrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j02" type="static" programID="0" offset="0">
        <phase duration="17" state="GgrrgGGgrG"/>
        <phase duration="5"  state="GgrrgGGgrr"/>
        <phase duration="3"  state="ygrryyygrr"/>
        <phase duration="6"  state="rGrrrrrGrr"/>
        <phase duration="3"  state="ryrrrrryrr"/>
        <phase duration="18" state="rrgGrrrrGr"/>
        <phase duration="5"  state="rrgGrrrrrr"/>
        <phase duration="3"  state="rryyrrrrrr"/>
    </tlLogic>
    <tlLogic id="j10" type="static" programID="0" offset="0">
        <phase duration="12" state="rrrgGGgrrrrrGGGgGrr"/>
        <phase duration="5"  state="rrrgGGgrrrrrGGGgrrr"/>
        <phase duration="3"  state="rrryyyyrrrrryyyyrrr"/>
        <phase duration="13" state="GGgrrrrgGGggrrrrrGr"/>
        <phase duration="5"  state="GGgrrrrgGGggrrrrrrr"/>
        <phase duration="3"  state="yygrrrryyyggrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrrGGrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrrryyrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j11" type="static" programID="0" offset="0">
        <phase duration="22" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="22" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j12" type="static" programID="0" offset="0">
        <phase duration="12" state="GGGgrrrgGGgrrrrrrGr"/>
        <phase duration="5"  state="GGGgrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrrr"/>
        <phase duration="13" state="rrrrGGgrrrrgGGggrrG"/>
        <phase duration="5"  state="rrrrGGgrrrrgGGggrrr"/>
        <phase duration="3"  state="rrrryygrrrryyyggrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrrGGrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrrryyrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j20" type="static" programID="0" offset="0">
        <phase duration="12" state="rrrgGGgrrrrrGGGgGrr"/>
        <phase duration="5"  state="rrrgGGgrrrrrGGGgrrr"/>
        <phase duration="3"  state="rrryyyyrrrrryyyyrrr"/>
        <phase duration="13" state="GGgrrrrgGGggrrrrrGr"/>
        <phase duration="5"  state="GGgrrrrgGGggrrrrrrr"/>
        <phase duration="3"  state="yygrrrryyyggrrrrrrr"/>
        <phase duration="6"  state="rrGrrrrrrrGGrrrrrrr"/>
        <phase duration="3"  state="rryrrrrrrryyrrrrrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j21" type="static" programID="0" offset="0">
        <phase duration="22" state="rrrrgGGGgrrrrgGGGgGrGr"/>
        <phase duration="5"  state="rrrrgGGGgrrrrgGGGgrrrr"/>
        <phase duration="3"  state="rrrryyyyyrrrryyyyyrrrr"/>
        <phase duration="22" state="gGGgrrrrrgGGgrrrrrrGrG"/>
        <phase duration="5"  state="gGGgrrrrrgGGgrrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrryyyyrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j22" type="static" programID="0" offset="0">
        <phase duration="12" state="GGGgrrrgGGgrrrrrrGr"/>
        <phase duration="5"  state="GGGgrrrgGGgrrrrrrrr"/>
        <phase duration="3"  state="yyyyrrryyyyrrrrrrrr"/>
        <phase duration="13" state="rrrrGGgrrrrgGGggrrG"/>
        <phase duration="5"  state="rrrrGGgrrrrgGGggrrr"/>
        <phase duration="3"  state="rrrryygrrrryyyggrrr"/>
        <phase duration="6"  state="rrrrrrGrrrrrrrGGrrr"/>
        <phase duration="3"  state="rrrrrryrrrrrrryyrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j30" type="static" programID="0" offset="0">
        <phase duration="17" state="rrgGGgGgGr"/>
        <phase duration="5"  state="rrgGGgGgrr"/>
        <phase duration="3"  state="rryyygygrr"/>
        <phase duration="6"  state="rrrrrGrGrr"/>
        <phase duration="3"  state="rrrrryryrr"/>
        <phase duration="18" state="gGrrrrrrrG"/>
        <phase duration="5"  state="gGrrrrrrrr"/>
        <phase duration="3"  state="yyrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j31" type="static" programID="0" offset="0">
        <phase duration="12" state="gGGgrrrrrrGGGgrrrrrG"/>
        <phase duration="5"  state="gGGgrrrrrrGGGgrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrryyyyrrrrrr"/>
        <phase duration="13" state="rrrrgGGGggrrrrGGgGrr"/>
        <phase duration="5"  state="rrrrgGGGggrrrrGGgrrr"/>
        <phase duration="3"  state="rrrryyyyggrrrryygrrr"/>
        <phase duration="6"  state="rrrrrrrrGGrrrrrrGrrr"/>
        <phase duration="3"  state="rrrrrrrryyrrrrrryrrr"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrGGG"/>
        <phase duration="5"  state="rrrrrrrrrrrrrrrrrrrr"/>
    </tlLogic>
    <tlLogic id="j32" type="static" programID="0" offset="0">
        <phase duration="17" state="GGggrrGGrr"/>
        <phase duration="3"  state="GGggrryyrr"/>
        <phase duration="6"  state="GGGGrrrrrr"/>
        <phase duration="3"  state="yyyyrrrrrr"/>
        <phase duration="13" state="rrrrGgrrrG"/>
        <phase duration="5"  state="rrrrGgrrrr"/>
        <phase duration="3"  state="rrrryyrrrr"/>
        <phase duration="5"  state="rrrrrrrrGG"/>
        <phase duration="5"  state="rrrrrrrrrr"/>
    </tlLogic>

    <junction id="j00" type="traffic_light" x="0.00" y="0.00" incLanes="j01_j00_0 j01_j00_1 j01_j00_2 j10_j00_0 j10_j00_1 j10_j00_2 rwj00off_j00_0 rwj00off_j00_1 :j00_w1_0 :j00_w2_0" intLanes=":j00_0_0 :j00_8_0 :j00_9_0 :j00_3_0 :j00_4_0 :j00_4_1 :j00_10_0 :j00_11_0 :j00_c0_0 :j00_c1_0" shape="-9.50,13.58 9.50,13.58 9.79,11.58 10.14,10.83 10.64,10.25 11.29,9.83 12.07,9.58 13.00,9.50 13.00,-9.50 10.31,-9.22 8.23,-8.53 6.54,-7.65 4.99,-6.81 3.36,-6.25 1.40,-6.19 -1.11,-6.86 -3.27,-1.26 -2.88,-0.17 -3.81,0.64 -5.47,1.64 -7.88,2.83 -11.03,4.19 -14.92,5.74 -12.77,11.34 -11.17,11.01 -10.57,11.14 -10.10,11.46 -9.77,11.97 -9.57,12.68" radius="3.50">
        <request index="0" response="0110001000" foes="0110001000" cont="0"/>
        <request index="1" response="1101111000" foes="1101111000" cont="1"/>
        <request index="2" response="1100000000" foes="1100000000" cont="1"/>
        <request index="3" response="1000000010" foes="1011000011" cont="0"/>
        <request index="4" response="1000000000" foes="1000000010" cont="0"/>
        <request index="5" response="1000000010" foes="1000000010" cont="0"/>
        <request index="6" response="0100001010" foes="0100001010" cont="1"/>
        <request index="7" response="0000001000" foes="0000001001" cont="1"/>
        <request index="8" response="0000000000" foes="0001000111" cont="0"/>
        <request index="9" response="0000000000" foes="0000111110" cont="0"/>
    </junction>
    <junction id="j01" type="traffic_light" x="0.00" y="160.00" incLanes="j02_j01_0 j02_j01_1 j02_j01_2 j11_j01_0 j11_j01_1 j11_j01_2 j11_j01_3 j00_j01_0 j00_j01_1 j00_j01_2 rwj01off_j01_0 rwj01off_j01_1 :j01_w1_0 :j01_w2_0 :j01_w3_0" intLanes=":j01_0_0 :j01_1_0 :j01_1_1 :j01_17_0 :j01_18_0 :j01_5_0 :j01_19_0 :j01_20_0 :j01_8_0 :j01_8_1 :j01_21_0 :j01_22_0 :j01_12_0 :j01_12_1 :j01_12_2 :j01_23_0 :j01_24_0 :j01_c0_0 :j01_c1_0 :j01_c2_0" shape="-9.50,176.50 9.50,176.50 9.79,174.79 10.14,174.14 10.64,173.64 11.29,173.29 12.07,173.07 13.00,173.00 13.00,147.00 11.29,146.71 10.64,146.36 10.14,145.86 9.79,145.21 9.57,144.43 9.50,143.50 -9.50,143.50 -9.77,146.54 -10.10,147.59 -10.57,148.33 -11.17,148.75 -11.90,148.86 -12.77,148.66 -14.92,154.26 -11.27,155.90 -8.83,157.54 -7.61,159.18 -7.61,160.82 -8.83,162.46 -11.27,164.10 -14.92,165.74 -12.77,171.34 -11.17,171.25 -10.57,171.67 -10.10,172.41 -9.77,173.46 -9.57,174.82" radius="3.50">
        <request index="0"  response="00110000000000000000" foes="00110000010000100000" cont="0"/>
        <request index="1"  response="10101000100000000000" foes="10101111110001100000" cont="0"/>
        <request index="2"  response="10101000000001000000" foes="10101111110001100000" cont="0"/>
        <request index="3"  response="01101000001101000000" foes="01101111001101100000" cont="1"/>
        <request index="4"  response="01100000001100000000" foes="01100000001100000000" cont="1"/>
        <request index="5"  response="01000000011100001111" foes="01011000011100001111" cont="0"/>
        <request index="6"  response="11000111011100001110" foes="11000111011100001110" cont="1"/>
        <request index="7"  response="11000000000000000000" foes="11000111000000000000" cont="1"/>
        <request index="8"  response="10100000000001010000" foes="10101111000001111000" cont="0"/>
        <request index="9"  response="10101000000001000000" foes="10101111000001111000" cont="0"/>
        <request index="10" response="10011000000001000111" foes="10011111000001100111" cont="1"/>
        <request index="11" response="10000000000000000110" foes="10000000000000000110" cont="1"/>
        <request index="12" response="01000000011110001110" foes="01000000011111001110" cont="0"/>
        <request index="13" response="01000000011110001110" foes="01000000011111001110" cont="0"/>
        <request index="14" response="01000000011110001110" foes="01000000011111001110" cont="0"/>
        <request index="15" response="00100000011100101110" foes="00100000011100101110" cont="1"/>
        <request index="16" response="00000000010000100001" foes="00000000010000100001" cont="1"/>
        <request index="17" response="00000000000000000000" foes="00001000001100011111" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000111000011111000" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00000000111111000110" cont="0"/>
    </junction>
    <junction id="j02" type="traffic_light" x="0.00" y="320.00" incLanes="j12_j02_0 j12_j02_1 j12_j02_2 j01_j02_0 j01_j02_1 j01_j02_2 rwj02off_j02_0 rwj02off_j02_1 :j02_w1_0 :j02_w2_0" intLanes=":j02_0_0 :j02_8_0 :j02_9_0 :j02_3_0 :j02_10_0 :j02_5_0 :j02_5_1 :j02_11_0 :j02_c0_0 :j02_c1_0" shape="13.00,329.50 13.00,310.50 11.29,310.17 10.64,309.75 10.14,309.17 9.79,308.42 9.57,307.50 9.50,306.42 -9.50,306.42 -9.77,308.03 -10.10,308.54 -10.57,308.86 -11.17,308.99 -11.90,308.92 -12.77,308.66 -14.92,314.26 -11.03,315.81 -7.88,317.17 -5.47,318.36 -3.81,319.36 -2.88,320.17 -2.70,320.81 -3.27,321.26 -1.11,326.86 1.40,326.19 3.36,326.25 4.99,326.81 6.54,327.65 8.23,328.53 10.31,329.22" radius="3.50">
        <request index="0" response="0100000000" foes="0110001000" cont="0"/>
        <request index="1" response="1101100000" foes="1101101000" cont="1"/>
        <request index="2" response="1101100000" foes="1101100000" cont="1"/>
        <request index="3" response="1011100011" foes="1011100011" cont="0"/>
        <request index="4" response="1000000000" foes="1000000000" cont="1"/>
        <request index="5" response="0100000100" foes="0100001110" cont="0"/>
        <request index="6" response="0100000000" foes="0100001110" cont="0"/>
        <request index="7" response="0000000001" foes="0000001001" cont="1"/>
        <request index="8" response="0000000000" foes="0001100111" cont="0"/>
        <request index="9" response="0000000000" foes="0000011110" cont="0"/>
    </junction>
    <junction id="j10" type="traffic_light" x="160.00" y="0.00" incLanes="j11_j10_0 j11_j10_1 j11_j10_2 j20_j10_0 j20_j10_1 j20_j10_2 rsj10off_j10_0 rsj10off_j10_1 j00_j10_0 j00_j10_1 j00_j10_2 :j10_w1_0 :j10_w2_0 :j10_w0_0" intLanes=":j10_16_0 :j10_1_0 :j10_17_0 :j10_18_0 :j10_4_0 :j10_4_1 :j10_19_0 :j10_20_0 :j10_8_0 :j10_8_1 :j10_21_0 :j10_22_0 :j10_12_0 :j10_13_0 :j10_13_1 :j10_23_0 :j10_c0_0 :j10_c1_0 :j10_c2_0" shape="150.50,13.00 169.50,13.00 169.83,11.29 170.25,10.64 170.83,10.14 171.58,9.79 172.50,9.57 173.58,9.50 173.58,-9.50 171.97,-9.77 171.46,-10.10 171.14,-10.57 171.01,-11.17 171.08,-11.90 171.34,-12.77 165.74,-14.92 164.10,-11.27 162.46,-8.83 160.82,-7.61 159.18,-7.61 157.54,-8.83 155.90,-11.27 154.26,-14.92 148.66,-12.77 148.99,-11.17 148.86,-10.57 148.54,-10.10 148.03,-9.77 147.32,-9.57 146.42,-9.50 146.42,9.50 148.42,9.79 149.17,10.14 149.75,10.64 150.17,11.29 150.42,12.07" radius="3.50">
        <request index="0"  response="1010000000000110000" foes="1010000000000110000" cont="1"/>
        <request index="1"  response="0011111000001110000" foes="0011111110001110000" cont="0"/>
        <request index="2"  response="0111110001101110000" foes="0111110001101110000" cont="1"/>
        <request index="3"  response="0110000000000000000" foes="0110000001100000000" cont="1"/>
        <request index="4"  response="1100000000000000101" foes="1101000011100000111" cont="0"/>
        <request index="5"  response="1100000010000000100" foes="1101000011100000111" cont="0"/>
        <request index="6"  response="0100111110000000100" foes="0100111111100000110" cont="1"/>
        <request index="7"  response="0100110000000000000" foes="0100110000000000000" cont="1"/>
        <request index="8"  response="0011110000001111000" foes="0011110000001111100" cont="0"/>
        <request index="9"  response="0011110000001111000" foes="0011110000001111100" cont="0"/>
        <request index="10" response="1001110000001110010" foes="1001110000001110010" cont="1"/>
        <request index="11" response="0000001000001000010" foes="0000001000001000010" cont="1"/>
        <request index="12" response="1000000100000000000" foes="1000000100001000010" cont="0"/>
        <request index="13" response="1100000010010000000" foes="1100000011111000110" cont="0"/>
        <request index="14" response="1100000010000000100" foes="1100000011111000110" cont="0"/>
        <request index="15" response="1010000010000110100" foes="1010000011100110110" cont="1"/>
        <request index="16" response="0000000000000000000" foes="0001000001100001111" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000110000011111100" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0001111010000110001" cont="0"/>
    </junction>
    <junction id="j11" type="traffic_light" x="160.00" y="160.00" incLanes="j12_j11_0 j12_j11_1 j12_j11_2 j21_j11_0 j21_j11_1 j21_j11_2 j21_j11_3 j10_j11_0 j10_j11_1 j10_j11_2 j01_j11_0 j01_j11_1 j01_j11_2 j01_j11_3 :j11_w1_0 :j11_w2_0 :j11_w3_0 :j11_w0_0" intLanes=":j11_18_0 :j11_1_0 :j11_1_1 :j11_19_0 :j11_20_0 :j11_5_0 :j11_5_1 :j11_5_2 :j11_21_0 :j11_22_0 :j11_10_0 :j11_10_1 :j11_23_0 :j11_24_0 :j11_14_0 :j11_14_1 :j11_14_2 :j11_25_0 :j11_c0_0 :j11_c1_0 :j11_c2_0 :j11_c3_0" shape="150.50,176.50 169.50,176.50 169.79,174.79 170.14,174.14 170.64,173.64 171.29,173.29 172.07,173.07 173.00,173.00 173.00,147.00 171.29,146.71 170.64,146.36 170.14,145.86 169.79,145.21 169.57,144.43 169.50,143.50 150.50,143.50 150.21,145.21 149.86,145.86 149.36,146.36 148.71,146.71 147.93,146.93 147.00,147.00 147.00,173.00 148.71,173.29 149.36,173.64 149.86,174.14 150.21,174.79 150.43,175.57" radius="3.50">
        <request index="0"  response="1001000000000011100000" foes="1001000000000011100000" cont="1"/>
        <request index="1"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="2"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="3"  response="0011111100110111100000" foes="0011111100110111100000" cont="1"/>
        <request index="4"  response="0011000000000000000000" foes="0011000000110000000000" cont="1"/>
        <request index="5"  response="1010000000000000001001" foes="1010100001110000001111" cont="0"/>
        <request index="6"  response="1010000000000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="7"  response="1010000001000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="8"  response="0110011101000000001000" foes="0110011101110000001110" cont="1"/>
        <request index="9"  response="0110011100000000000000" foes="0110011100000000000000" cont="1"/>
        <request index="10" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="11" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="12" response="1100111100000111100110" foes="1100111100000111100110" cont="1"/>
        <request index="13" response="1100000000000000000000" foes="1100000000000000000110" cont="1"/>
        <request index="14" response="1010000001001000000000" foes="1010000001111100001110" cont="0"/>
        <request index="15" response="1010000001000000000000" foes="1010000001111100001110" cont="0"/>
        <request index="16" response="1010000001000000001000" foes="1010000001111100001110" cont="0"/>
        <request index="17" response="1001000001000011101000" foes="1001000001110011101110" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000100000110000011111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000011100001111111000" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000011111100000110" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111111000011100001" cont="0"/>
    </junction>
    <junction id="j12" type="traffic_light" x="160.00" y="320.00" incLanes="j22_j12_0 j22_j12_1 j22_j12_2 j11_j12_0 j11_j12_1 j11_j12_2 j02_j12_0 j02_j12_1 j02_j12_2 rnj12off_j12_0 rnj12off_j12_1 :j12_w1_0 :j12_w2_0 :j12_w3_0" intLanes=":j12_0_0 :j12_1_0 :j12_1_1 :j12_16_0 :j12_17_0 :j12_5_0 :j12_18_0 :j12_19_0 :j12_8_0 :j12_8_1 :j12_20_0 :j12_21_0 :j12_12_0 :j12_12_1 :j12_22_0 :j12_23_0 :j12_c0_0 :j12_c1_0 :j12_c2_0" shape="165.74,334.92 171.34,332.77 171.01,331.17 171.14,330.57 171.46,330.10 171.97,329.77 172.68,329.57 173.58,329.50 173.58,310.50 171.58,310.21 170.83,309.86 170.25,309.36 169.83,308.71 169.58,307.93 169.50,307.00 150.50,307.00 150.17,308.71 149.75,309.36 149.17,309.86 148.42,310.21 147.50,310.43 146.42,310.50 146.42,329.50 148.03,329.77 148.54,330.10 148.86,330.57 148.99,331.17 148.92,331.90 148.66,332.77 154.26,334.92 155.90,331.27 157.54,328.83 159.18,327.61 160.82,327.61 162.46,328.83 164.10,331.27" radius="3.50">
        <request index="0"  response="0011000000000000000" foes="0011000010000100000" cont="0"/>
        <request index="1"  response="1010100100000000000" foes="1010111110001100000" cont="0"/>
        <request index="2"  response="1010100000001000000" foes="1010111110001100000" cont="0"/>
        <request index="3"  response="0110100001101000000" foes="0110111001101100000" cont="1"/>
        <request index="4"  response="0110000001100000000" foes="0110000001100000000" cont="1"/>
        <request index="5"  response="0100000011100001111" foes="0101100011100001111" cont="0"/>
        <request index="6"  response="1100011011100001110" foes="1100011011100001110" cont="1"/>
        <request index="7"  response="1100000000000000000" foes="1100011000000000000" cont="1"/>
        <request index="8"  response="1010000000001010000" foes="1010111000001111000" cont="0"/>
        <request index="9"  response="1010100000001000000" foes="1010111000001111000" cont="0"/>
        <request index="10" response="1001100000001000111" foes="1001111000001100111" cont="1"/>
        <request index="11" response="1000000000000000110" foes="1000000000000000110" cont="1"/>
        <request index="12" response="0100000011110001110" foes="0100000011111001110" cont="0"/>
        <request index="13" response="0100000011110001110" foes="0100000011111001110" cont="0"/>
        <request index="14" response="0010000011100101110" foes="0010000011100101110" cont="1"/>
        <request index="15" response="0000000010000100001" foes="0000000010000100001" cont="1"/>
        <request index="16" response="0000000000000000000" foes="0000100001100011111" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000011000011111000" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000000111111000110" cont="0"/>
    </junction>
    <junction id="j20" type="traffic_light" x="320.00" y="0.00" incLanes="j21_j20_0 j21_j20_1 j21_j20_2 j30_j20_0 j30_j20_1 j30_j20_2 rsj20off_j20_0 rsj20off_j20_1 j10_j20_0 j10_j20_1 j10_j20_2 :j20_w1_0 :j20_w2_0 :j20_w0_0" intLanes=":j20_16_0 :j20_1_0 :j20_17_0 :j20_18_0 :j20_4_0 :j20_4_1 :j20_19_0 :j20_20_0 :j20_8_0 :j20_8_1 :j20_21_0 :j20_22_0 :j20_12_0 :j20_13_0 :j20_13_1 :j20_23_0 :j20_c0_0 :j20_c1_0 :j20_c2_0" shape="310.50,13.00 329.50,13.00 329.83,11.29 330.25,10.64 330.83,10.14 331.58,9.79 332.50,9.57 333.58,9.50 333.58,-9.50 331.97,-9.77 331.46,-10.10 331.14,-10.57 331.01,-11.17 331.08,-11.90 331.34,-12.77 325.74,-14.92 324.10,-11.27 322.46,-8.83 320.82,-7.61 319.18,-7.61 317.54,-8.83 315.90,-11.27 314.26,-14.92 308.66,-12.77 308.99,-11.17 308.86,-10.57 308.54,-10.10 308.03,-9.77 307.32,-9.57 306.42,-9.50 306.42,9.50 308.42,9.79 309.17,10.14 309.75,10.64 310.17,11.29 310.42,12.07" radius="3.50">
        <request index="0"  response="1010000000000110000" foes="1010000000000110000" cont="1"/>
        <request index="1"  response="0011111000001110000" foes="0011111110001110000" cont="0"/>
        <request index="2"  response="0111110001101110000" foes="0111110001101110000" cont="1"/>
        <request index="3"  response="0110000000000000000" foes="0110000001100000000" cont="1"/>
        <request index="4"  response="1100000000000000101" foes="1101000011100000111" cont="0"/>
        <request index="5"  response="1100000010000000100" foes="1101000011100000111" cont="0"/>
        <request index="6"  response="0100111110000000100" foes="0100111111100000110" cont="1"/>
        <request index="7"  response="0100110000000000000" foes="0100110000000000000" cont="1"/>
        <request index="8"  response="0011110000001111000" foes="0011110000001111100" cont="0"/>
        <request index="9"  response="0011110000001111000" foes="0011110000001111100" cont="0"/>
        <request index="10" response="1001110000001110010" foes="1001110000001110010" cont="1"/>
        <request index="11" response="0000001000001000010" foes="0000001000001000010" cont="1"/>
        <request index="12" response="1000000100000000000" foes="1000000100001000010" cont="0"/>
        <request index="13" response="1100000010010000000" foes="1100000011111000110" cont="0"/>
        <request index="14" response="1100000010000000100" foes="1100000011111000110" cont="0"/>
        <request index="15" response="1010000010000110100" foes="1010000011100110110" cont="1"/>
        <request index="16" response="0000000000000000000" foes="0001000001100001111" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000110000011111100" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0001111010000110001" cont="0"/>
    </junction>
    <junction id="j21" type="traffic_light" x="320.00" y="160.00" incLanes="j22_j21_0 j22_j21_1 j22_j21_2 j31_j21_0 j31_j21_1 j31_j21_2 j31_j21_3 j20_j21_0 j20_j21_1 j20_j21_2 j11_j21_0 j11_j21_1 j11_j21_2 j11_j21_3 :j21_w1_0 :j21_w2_0 :j21_w3_0 :j21_w0_0" intLanes=":j21_18_0 :j21_1_0 :j21_1_1 :j21_19_0 :j21_20_0 :j21_5_0 :j21_5_1 :j21_5_2 :j21_21_0 :j21_22_0 :j21_10_0 :j21_10_1 :j21_23_0 :j21_24_0 :j21_14_0 :j21_14_1 :j21_14_2 :j21_25_0 :j21_c0_0 :j21_c1_0 :j21_c2_0 :j21_c3_0" shape="310.50,176.50 329.50,176.50 329.79,174.79 330.14,174.14 330.64,173.64 331.29,173.29 332.07,173.07 333.00,173.00 333.00,147.00 331.29,146.71 330.64,146.36 330.14,145.86 329.79,145.21 329.57,144.43 329.50,143.50 310.50,143.50 310.21,145.21 309.86,145.86 309.36,146.36 308.71,146.71 307.93,146.93 307.00,147.00 307.00,173.00 308.71,173.29 309.36,173.64 309.86,174.14 310.21,174.79 310.43,175.57" radius="3.50">
        <request index="0"  response="1001000000000011100000" foes="1001000000000011100000" cont="1"/>
        <request index="1"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="2"  response="0101111110000111100000" foes="0101111111000111100000" cont="0"/>
        <request index="3"  response="0011111100110111100000" foes="0011111100110111100000" cont="1"/>
        <request index="4"  response="0011000000000000000000" foes="0011000000110000000000" cont="1"/>
        <request index="5"  response="1010000000000000001001" foes="1010100001110000001111" cont="0"/>
        <request index="6"  response="1010000000000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="7"  response="1010000001000000001000" foes="1010100001110000001111" cont="0"/>
        <request index="8"  response="0110011101000000001000" foes="0110011101110000001110" cont="1"/>
        <request index="9"  response="0110011100000000000000" foes="0110011100000000000000" cont="1"/>
        <request index="10" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="11" response="0101111100000111110000" foes="0101111100000111111000" cont="0"/>
        <request index="12" response="1100111100000111100110" foes="1100111100000111100110" cont="1"/>
        <request index="13" response="1100000000000000000000" foes="1100000000000000000110" cont="1"/>
        <request index="14" response="1010000001001000000000" foes="1010000001111100001110" cont="0"/>
        <request index="15" response="1010000001000000000000" foes="1010000001111100001110" cont="0"/>
        <request index="16" response="1010000001000000001000" foes="1010000001111100001110" cont="0"/>
        <request index="17" response="1001000001000011101000" foes="1001000001110011101110" cont="1"/>
        <request index="18" response="0000000000000000000000" foes="0000100000110000011111" cont="0"/>
        <request index="19" response="0000000000000000000000" foes="0000011100001111111000" cont="0"/>
        <request index="20" response="0000000000000000000000" foes="0000000011111100000110" cont="0"/>
        <request index="21" response="0000000000000000000000" foes="0000111111000011100001" cont="0"/>
    </junction>
    <junction id="j22" type="traffic_light" x="320.00" y="320.00" incLanes="j32_j22_0 j32_j22_1 j32_j22_2 j21_j22_0 j21_j22_1 j21_j22_2 j12_j22_0 j12_j22_1 j12_j22_2 rnj22off_j22_0 rnj22off_j22_1 :j22_w1_0 :j22_w2_0 :j22_w3_0" intLanes=":j22_0_0 :j22_1_0 :j22_1_1 :j22_16_0 :j22_17_0 :j22_5_0 :j22_18_0 :j22_19_0 :j22_8_0 :j22_8_1 :j22_20_0 :j22_21_0 :j22_12_0 :j22_12_1 :j22_22_0 :j22_23_0 :j22_c0_0 :j22_c1_0 :j22_c2_0" shape="325.74,334.92 331.34,332.77 331.01,331.17 331.14,330.57 331.46,330.10 331.97,329.77 332.68,329.57 333.58,329.50 333.58,310.50 331.58,310.21 330.83,309.86 330.25,309.36 329.83,308.71 329.58,307.93 329.50,307.00 310.50,307.00 310.17,308.71 309.75,309.36 309.17,309.86 308.42,310.21 307.50,310.43 306.42,310.50 306.42,329.50 308.03,329.77 308.54,330.10 308.86,330.57 308.99,331.17 308.92,331.90 308.66,332.77 314.26,334.92 315.90,331.27 317.54,328.83 319.18,327.61 320.82,327.61 322.46,328.83 324.10,331.27" radius="3.50">
        <request index="0"  response="0011000000000000000" foes="0011000010000100000" cont="0"/>
        <request index="1"  response="1010100100000000000" foes="1010111110001100000" cont="0"/>
        <request index="2"  response="1010100000001000000" foes="1010111110001100000" cont="0"/>
        <request index="3"  response="0110100001101000000" foes="0110111001101100000" cont="1"/>
        <request index="4"  response="0110000001100000000" foes="0110000001100000000" cont="1"/>
        <request index="5"  response="0100000011100001111" foes="0101100011100001111" cont="0"/>
        <request index="6"  response="1100011011100001110" foes="1100011011100001110" cont="1"/>
        <request index="7"  response="1100000000000000000" foes="1100011000000000000" cont="1"/>
        <request index="8"  response="1010000000001010000" foes="1010111000001111000" cont="0"/>
        <request index="9"  response="1010100000001000000" foes="1010111000001111000" cont="0"/>
        <request index="10" response="1001100000001000111" foes="1001111000001100111" cont="1"/>
        <request index="11" response="1000000000000000110" foes="1000000000000000110" cont="1"/>
        <request index="12" response="0100000011110001110" foes="0100000011111001110" cont="0"/>
        <request index="13" response="0100000011110001110" foes="0100000011111001110" cont="0"/>
        <request index="14" response="0010000011100101110" foes="0010000011100101110" cont="1"/>
        <request index="15" response="0000000010000100001" foes="0000000010000100001" cont="1"/>
        <request index="16" response="0000000000000000000" foes="0000100001100011111" cont="0"/>
        <request index="17" response="0000000000000000000" foes="0000011000011111000" cont="0"/>
        <request index="18" response="0000000000000000000" foes="0000000111111000110" cont="0"/>
    </junction>
    <junction id="j30" type="traffic_light" x="480.00" y="0.00" incLanes="j31_j30_0 j31_j30_1 j31_j30_2 rej30off_j30_0 rej30off_j30_1 j20_j30_0 j20_j30_1 j20_j30_2 :j30_w1_0 :j30_w0_0" intLanes=":j30_8_0 :j30_1_0 :j30_9_0 :j30_3_0 :j30_3_1 :j30_10_0 :j30_6_0 :j30_11_0 :j30_c0_0 :j30_c1_0" shape="470.50,13.58 489.50,13.58 489.77,11.97 490.10,11.46 490.57,11.14 491.17,11.01 491.90,11.08 492.77,11.34 494.92,5.74 491.03,4.19 487.88,2.83 485.47,1.64 483.81,0.64 482.88,-0.17 482.70,-0.81 483.27,-1.26 481.11,-6.86 478.60,-6.19 476.64,-6.25 475.01,-6.81 473.46,-7.65 471.77,-8.53 469.69,-9.22 467.00,-9.50 467.00,9.50 468.71,9.83 469.36,10.25 469.86,10.83 470.21,11.58 470.43,12.50" radius="3.50">
        <request index="0" response="1100011000" foes="1100011000" cont="1"/>
        <request index="1" response="0111111000" foes="0111111000" cont="0"/>
        <request index="2" response="0100000000" foes="0100000000" cont="1"/>
        <request index="3" response="1000000001" foes="1010000011" cont="0"/>
        <request index="4" response="1000000000" foes="1010000011" cont="0"/>
        <request index="5" response="0001000000" foes="0001000010" cont="1"/>
        <request index="6" response="1000000000" foes="1000100010" cont="0"/>
        <request index="7" response="1100011000" foes="1100011010" cont="1"/>
        <request index="8" response="0000000000" foes="0010000111" cont="0"/>
        <request index="9" response="0000000000" foes="0011011001" cont="0"/>
    </junction>
    <junction id="j31" type="traffic_light" x="480.00" y="160.00" incLanes="j32_j31_0 j32_j31_1 j32_j31_2 rej31off_j31_0 rej31off_j31_1 j30_j31_0 j30_j31_1 j30_j31_2 j21_j31_0 j21_j31_1 j21_j31_2 j21_j31_3 :j31_w1_0 :j31_w3_0 :j31_w0_0" intLanes=":j31_17_0 :j31_1_0 :j31_1_1 :j31_18_0 :j31_19_0 :j31_5_0 :j31_5_1 :j31_5_2 :j31_20_0 :j31_21_0 :j31_10_0 :j31_11_0 :j31_11_1 :j31_22_0 :j31_23_0 :j31_15_0 :j31_24_0 :j31_c0_0 :j31_c1_0 :j31_c2_0" shape="470.50,176.50 489.50,176.50 489.77,173.46 490.10,172.41 490.57,171.67 491.17,171.25 491.90,171.14 492.77,171.34 494.92,165.74 491.27,164.10 488.83,162.46 487.61,160.82 487.61,159.18 488.83,157.54 491.27,155.90 494.92,154.26 492.77,148.66 491.17,148.75 490.57,148.33 490.10,147.59 489.77,146.54 489.57,145.18 489.50,143.50 470.50,143.50 470.21,145.21 469.86,145.86 469.36,146.36 468.71,146.71 467.93,146.93 467.00,147.00 467.00,173.00 468.71,173.29 469.36,173.64 469.86,174.14 470.21,174.79 470.43,175.57" radius="3.50">
        <request index="0"  response="10100000000000000000" foes="10100000000011100000" cont="1"/>
        <request index="1"  response="01110100000000000000" foes="01111110000111100000" cont="0"/>
        <request index="2"  response="01110000000100000000" foes="01111110000111100000" cont="0"/>
        <request index="3"  response="00110001111100000000" foes="00111001111111100000" cont="1"/>
        <request index="4"  response="00100001100000000000" foes="00100001100000000000" cont="1"/>
        <request index="5"  response="10000011100000001111" foes="10010011100000001111" cont="0"/>
        <request index="6"  response="10000011100000001111" foes="10010011100000001111" cont="0"/>
        <request index="7"  response="10000011100000001111" foes="10010011100000001111" cont="0"/>
        <request index="8"  response="01001011100000001110" foes="01001011100000001110" cont="1"/>
        <request index="9"  response="00001000010000001000" foes="00001000010000001000" cont="1"/>
        <request index="10" response="01000000001000000000" foes="01001000001000001000" cont="0"/>
        <request index="11" response="01100000000100010000" foes="01111000000111111000" cont="0"/>
        <request index="12" response="01110000000100000000" foes="01111000000111111000" cont="0"/>
        <request index="13" response="11010000000100000110" foes="11011000000111100110" cont="1"/>
        <request index="14" response="11000000000000000110" foes="11000000000000000110" cont="1"/>
        <request index="15" response="10000011110000001110" foes="10000011111100001110" cont="0"/>
        <request index="16" response="10100011100011101110" foes="10100011100011101110" cont="1"/>
        <request index="17" response="00000000000000000000" foes="00010001100000011111" cont="0"/>
        <request index="18" response="00000000000000000000" foes="00000111110100000110" cont="0"/>
        <request index="19" response="00000000000000000000" foes="00011110000011100001" cont="0"/>
    </junction>
    <junction id="j32" type="traffic_light" x="480.00" y="320.00" incLanes="rej32off_j32_0 rej32off_j32_1 j31_j32_0 j31_j32_1 j31_j32_2 j22_j32_0 j22_j32_1 j22_j32_2 :j32_w2_0 :j32_w0_0" intLanes=":j32_0_0 :j32_0_1 :j32_8_0 :j32_9_0 :j32_4_0 :j32_10_0 :j32_11_0 :j32_7_0 :j32_c0_0 :j32_c1_0" shape="481.11,326.86 483.27,321.26 482.88,320.17 483.81,319.36 485.47,318.36 487.88,317.17 491.03,315.81 494.92,314.26 492.77,308.66 491.17,308.99 490.57,308.86 490.10,308.54 489.77,308.03 489.57,307.32 489.50,306.42 470.50,306.42 470.21,308.42 469.86,309.17 469.36,309.75 468.71,310.17 467.93,310.42 467.00,310.50 467.00,329.50 469.69,329.22 471.77,328.53 473.46,327.65 475.01,326.81 476.64,326.25 478.60,326.19" radius="3.50">
        <request index="0" response="1000000000" foes="1000100000" cont="0"/>
        <request index="1" response="1000100000" foes="1000100000" cont="0"/>
        <request index="2" response="0110100000" foes="0110100000" cont="1"/>
        <request index="3" response="0010000000" foes="0010010000" cont="1"/>
        <request index="4" response="0110001000" foes="0110001000" cont="0"/>
        <request index="5" response="1110000111" foes="1110000111" cont="1"/>
        <request index="6" response="1100000000" foes="1100000000" cont="1"/>
        <request index="7" response="1000100000" foes="1000111100" cont="0"/>
        <request index="8" response="0000000000" foes="0001110100" cont="0"/>
        <request index="9" response="0000000000" foes="0011100011" cont="0"/>
    </junction>
    <junction id="rc_ne" type="priority" x="610.00" y="450.00" incLanes="rnj22on_rc_ne_0 rnj22on_rc_ne_1" intLanes=":rc_ne_0_0 :rc_ne_0_1" shape="610.00,443.00 603.00,443.00 603.00,450.00 606.43,449.43 607.71,448.71 608.71,447.71 609.43,446.43 609.86,444.86" radius="6.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="rc_nw" type="priority" x="-130.00" y="450.00" incLanes="rwj02on_rc_nw_0 rwj02on_rc_nw_1" intLanes=":rc_nw_0_0 :rc_nw_0_1" shape="-123.00,450.00 -123.00,443.00 -130.00,443.00 -129.43,446.43 -128.71,447.71 -127.71,448.71 -126.43,449.43 -124.86,449.86" radius="6.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="rc_se" type="priority" x="610.00" y="-130.00" incLanes="rej30on_rc_se_0 rej30on_rc_se_1" intLanes=":rc_se_0_0 :rc_se_0_1" shape="603.00,-123.00 610.00,-123.00 609.43,-126.43 608.71,-127.71 607.71,-128.71 606.43,-129.43 604.86,-129.86 603.00,-130.00" radius="6.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="rc_sw" type="priority" x="-130.00" y="-130.00" incLanes="rsj10on_rc_sw_0 rsj10on_rc_sw_1" intLanes=":rc_sw_0_0 :rc_sw_0_1" shape="-130.00,-123.00 -123.00,-123.00 -123.00,-130.00 -126.43,-129.43 -127.71,-128.71 -128.71,-127.71 -129.43,-126.43 -129.86,-124.86" radius="6.00">
        <request index="0" response="00" foes="00" cont="0"/>
        <request index="1" response="00" foes="00" cont="0"/>
    </junction>
    <junction id="rej30off" type="priority" x="610.00" y="50.00" incLanes="rej31on_rej30off_0 rej31on_rej30off_1" intLanes=":rej30off_0_0 :rej30off_1_0 :rej30off_1_1" shape="603.00,55.36 610.00,55.36 610.00,45.69 603.00,45.69 602.88,46.43 602.72,46.67 602.51,46.82 602.23,46.88 601.89,46.85 601.49,46.73 599.33,52.33 601.13,53.15 601.80,53.57 602.33,54.01 602.70,54.45 602.93,54.90" radius="1.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="rej30on" type="priority" x="610.00" y="-50.00" incLanes="rej30off_rej30on_0 rej30off_rej30on_1 j30_rej30on_0 j30_rej30on_1" intLanes=":rej30on_0_0 :rej30on_0_1 :rej30on_2_0" shape="603.00,-45.69 610.00,-45.69 610.00,-55.36 603.00,-55.36 602.70,-54.45 602.33,-54.01 601.80,-53.57 601.13,-53.15 600.31,-52.73 599.33,-52.33 601.49,-46.73 602.23,-46.88 602.51,-46.82 602.72,-46.67 602.88,-46.43 602.97,-46.11" radius="1.62">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="rej31off" type="priority" x="610.00" y="210.00" incLanes="rej32on_rej31off_0 rej32on_rej31off_1" intLanes=":rej31off_0_0 :rej31off_1_0 :rej31off_1_1" shape="603.00,215.36 610.00,215.36 610.00,205.69 603.00,205.69 602.88,206.43 602.72,206.67 602.51,206.82 602.23,206.88 601.89,206.85 601.49,206.73 599.33,212.33 601.13,213.15 601.80,213.57 602.33,214.01 602.70,214.45 602.93,214.90" radius="1.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="rej31on" type="priority" x="610.00" y="110.00" incLanes="rej31off_rej31on_0 rej31off_rej31on_1 j31_rej31on_0 j31_rej31on_1" intLanes=":rej31on_0_0 :rej31on_0_1 :rej31on_2_0" shape="603.00,114.31 610.00,114.31 610.00,104.64 603.00,104.64 602.70,105.55 602.33,105.99 601.80,106.43 601.13,106.85 600.31,107.27 599.33,107.67 601.49,113.27 602.23,113.12 602.51,113.18 602.72,113.33 602.88,113.57 602.97,113.89" radius="1.62">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="rej32off" type="priority" x="610.00" y="370.00" incLanes="rc_ne_rej32off_0 rc_ne_rej32off_1" intLanes=":rej32off_0_0 :rej32off_1_0 :rej32off_1_1" shape="603.00,375.36 610.00,375.36 610.00,365.69 603.00,365.69 602.88,366.43 602.72,366.67 602.51,366.82 602.23,366.88 601.89,366.85 601.49,366.73 599.33,372.33 601.13,373.15 601.80,373.57 602.33,374.01 602.70,374.45 602.93,374.90" radius="1.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="rej32on" type="priority" x="610.00" y="270.00" incLanes="rej32off_rej32on_0 rej32off_rej32on_1 j32_rej32on_0 j32_rej32on_1" intLanes=":rej32on_0_0 :rej32on_0_1 :rej32on_2_0" shape="603.00,274.31 610.00,274.31 610.00,264.64 603.00,264.64 602.70,265.55 602.33,265.99 601.80,266.43 601.13,266.85 600.31,267.27 599.33,267.67 601.49,273.27 602.23,273.12 602.51,273.18 602.72,273.33 602.88,273.57 602.97,273.89" radius="1.62">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="rnj12off" type="priority" x="110.00" y="450.00" incLanes="rc_nw_rnj12off_0 rc_nw_rnj12off_1" intLanes=":rnj12off_0_0 :rnj12off_1_0 :rnj12off_1_1" shape="114.31,450.00 114.31,443.00 113.57,442.88 113.33,442.72 113.18,442.51 113.12,442.23 113.15,441.89 113.27,441.49 107.67,439.33 106.85,441.13 106.43,441.80 105.99,442.33 105.55,442.70 105.10,442.93 104.64,443.00 104.64,450.00" radius="1.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="rnj12on" type="priority" x="210.00" y="450.00" incLanes="j12_rnj12on_0 j12_rnj12on_1 rnj12off_rnj12on_0 rnj12off_rnj12on_1" intLanes=":rnj12on_0_0 :rnj12on_1_0 :rnj12on_1_1" shape="215.36,450.00 215.36,443.00 214.45,442.70 214.01,442.33 213.57,441.80 213.15,441.13 212.73,440.31 212.33,439.33 206.73,441.49 206.88,442.23 206.82,442.51 206.67,442.72 206.43,442.88 206.11,442.97 205.69,443.00 205.69,450.00" radius="1.62">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rnj22off" type="priority" x="270.00" y="450.00" incLanes="rnj12on_rnj22off_0 rnj12on_rnj22off_1" intLanes=":rnj22off_0_0 :rnj22off_1_0 :rnj22off_1_1" shape="274.31,450.00 274.31,443.00 273.57,442.88 273.33,442.72 273.18,442.51 273.12,442.23 273.15,441.89 273.27,441.49 267.67,439.33 266.85,441.13 266.43,441.80 265.99,442.33 265.55,442.70 265.10,442.93 264.64,443.00 264.64,450.00" radius="1.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="rnj22on" type="priority" x="370.00" y="450.00" incLanes="j22_rnj22on_0 j22_rnj22on_1 rnj22off_rnj22on_0 rnj22off_rnj22on_1" intLanes=":rnj22on_0_0 :rnj22on_1_0 :rnj22on_1_1" shape="375.36,450.00 375.36,443.00 374.45,442.70 374.01,442.33 373.57,441.80 373.15,441.13 372.73,440.31 372.33,439.33 366.73,441.49 366.88,442.23 366.82,442.51 366.67,442.72 366.43,442.88 366.11,442.97 365.69,443.00 365.69,450.00" radius="1.62">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rsj10off" type="priority" x="210.00" y="-130.00" incLanes="rsj20on_rsj10off_0 rsj20on_rsj10off_1" intLanes=":rsj10off_0_0 :rsj10off_1_0 :rsj10off_1_1" shape="215.36,-123.00 215.36,-130.00 205.69,-130.00 205.69,-123.00 206.43,-122.88 206.67,-122.72 206.82,-122.51 206.88,-122.23 206.85,-121.89 206.73,-121.49 212.33,-119.33 213.15,-121.13 213.57,-121.80 214.01,-122.33 214.45,-122.70 214.90,-122.93" radius="1.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="rsj10on" type="priority" x="110.00" y="-130.00" incLanes="j10_rsj10on_0 j10_rsj10on_1 rsj10off_rsj10on_0 rsj10off_rsj10on_1" intLanes=":rsj10on_0_0 :rsj10on_1_0 :rsj10on_1_1" shape="107.67,-119.33 113.27,-121.49 113.12,-122.23 113.18,-122.51 113.33,-122.72 113.57,-122.88 113.89,-122.97 114.31,-123.00 114.31,-130.00 104.64,-130.00 104.64,-123.00 105.55,-122.70 105.99,-122.33 106.43,-121.80 106.85,-121.13 107.27,-120.31" radius="1.62">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rsj20off" type="priority" x="370.00" y="-130.00" incLanes="rc_se_rsj20off_0 rc_se_rsj20off_1" intLanes=":rsj20off_0_0 :rsj20off_1_0 :rsj20off_1_1" shape="375.36,-123.00 375.36,-130.00 365.69,-130.00 365.69,-123.00 366.43,-122.88 366.67,-122.72 366.82,-122.51 366.88,-122.23 366.85,-121.89 366.73,-121.49 372.33,-119.33 373.15,-121.13 373.57,-121.80 374.01,-122.33 374.45,-122.70 374.90,-122.93" radius="1.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="rsj20on" type="priority" x="270.00" y="-130.00" incLanes="j20_rsj20on_0 j20_rsj20on_1 rsj20off_rsj20on_0 rsj20off_rsj20on_1" intLanes=":rsj20on_0_0 :rsj20on_1_0 :rsj20on_1_1" shape="267.67,-119.33 273.27,-121.49 273.12,-122.23 273.18,-122.51 273.33,-122.72 273.57,-122.88 273.89,-122.97 274.31,-123.00 274.31,-130.00 264.64,-130.00 264.64,-123.00 265.55,-122.70 265.99,-122.33 266.43,-121.80 266.85,-121.13 267.27,-120.31" radius="1.62">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rwj00off" type="priority" x="-130.00" y="-50.00" incLanes="rc_sw_rwj00off_0 rc_sw_rwj00off_1" intLanes=":rwj00off_0_0 :rwj00off_1_0 :rwj00off_1_1" shape="-130.00,-45.69 -123.00,-45.69 -122.88,-46.43 -122.72,-46.67 -122.51,-46.82 -122.23,-46.88 -121.89,-46.85 -121.49,-46.73 -119.33,-52.33 -121.13,-53.15 -121.80,-53.57 -122.33,-54.01 -122.70,-54.45 -122.93,-54.90 -123.00,-55.36 -130.00,-55.36" radius="1.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="rwj00on" type="priority" x="-130.00" y="50.00" incLanes="j00_rwj00on_0 j00_rwj00on_1 rwj00off_rwj00on_0 rwj00off_rwj00on_1" intLanes=":rwj00on_0_0 :rwj00on_1_0 :rwj00on_1_1" shape="-130.00,55.36 -123.00,55.36 -122.70,54.45 -122.33,54.01 -121.80,53.57 -121.13,53.15 -120.31,52.73 -119.33,52.33 -121.49,46.73 -122.23,46.88 -122.51,46.82 -122.72,46.67 -122.88,46.43 -122.97,46.11 -123.00,45.69 -130.00,45.69" radius="1.62">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rwj01off" type="priority" x="-130.00" y="110.00" incLanes="rwj00on_rwj01off_0 rwj00on_rwj01off_1" intLanes=":rwj01off_0_0 :rwj01off_1_0 :rwj01off_1_1" shape="-130.00,114.31 -123.00,114.31 -122.88,113.57 -122.72,113.33 -122.51,113.18 -122.23,113.12 -121.89,113.15 -121.49,113.27 -119.33,107.67 -121.13,106.85 -121.80,106.43 -122.33,105.99 -122.70,105.55 -122.93,105.10 -123.00,104.64 -130.00,104.64" radius="1.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="rwj01on" type="priority" x="-130.00" y="210.00" incLanes="j01_rwj01on_0 j01_rwj01on_1 rwj01off_rwj01on_0 rwj01off_rwj01on_1" intLanes=":rwj01on_0_0 :rwj01on_1_0 :rwj01on_1_1" shape="-130.00,215.36 -123.00,215.36 -122.70,214.45 -122.33,214.01 -121.80,213.57 -121.13,213.15 -120.31,212.73 -119.33,212.33 -121.49,206.73 -122.23,206.88 -122.51,206.82 -122.72,206.67 -122.88,206.43 -122.97,206.11 -123.00,205.69 -130.00,205.69" radius="1.62">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>
    <junction id="rwj02off" type="priority" x="-130.00" y="270.00" incLanes="rwj01on_rwj02off_0 rwj01on_rwj02off_1" intLanes=":rwj02off_0_0 :rwj02off_1_0 :rwj02off_1_1" shape="-130.00,274.31 -123.00,274.31 -122.88,273.57 -122.72,273.33 -122.51,273.18 -122.23,273.12 -121.89,273.15 -121.49,273.27 -119.33,267.67 -121.13,266.85 -121.80,266.43 -122.33,265.99 -122.70,265.55 -122.93,265.10 -123.00,264.64 -130.00,264.64" radius="1.62">
        <request index="0" response="000" foes="000" cont="0"/>
        <request index="1" response="000" foes="000" cont="0"/>
        <request index="2" response="000" foes="000" cont="0"/>
    </junction>
    <junction id="rwj02on" type="priority" x="-130.00" y="370.00" incLanes="j02_rwj02on_0 j02_rwj02on_1 rwj02off_rwj02on_0 rwj02off_rwj02on_1" intLanes=":rwj02on_0_0 :rwj02on_1_0 :rwj02on_1_1" shape="-130.00,375.36 -123.00,375.36 -122.70,374.45 -122.33,374.01 -121.80,373.57 -121.13,373.15 -120.31,372.73 -119.33,372.33 -121.49,366.73 -122.23,366.88 -122.51,366.82 -122.72,366.67 -122.88,366.43 -122.97,366.11 -123.00,365.69 -130.00,365.69" radius="1.62">
        <request index="0" response="110" foes="110" cont="0"/>
        <request index="1" response="000" foes="001" cont="0"/>
        <request index="2" response="000" foes="001" cont="0"/>
    </junction>

    <junction id=":j00_8_0" type="internal" x="9.00" y="-1.16" incLanes=":j00_1_0" intLanes=":j00_3_0 :j00_4_0 :j00_4_1 :j00_6_0 :j00_c0_0 :j00_c1_0"/>
    <junction id=":j00_9_0" type="internal" x="5.93" y="9.58" incLanes=":j00_2_0" intLanes=":j00_c0_0 :j00_c1_0"/>
    <junction id=":j00_10_0" type="internal" x="-0.03" y="0.42" incLanes=":j00_6_0 j10_j00_2" intLanes=":j00_1_0 :j00_3_0 :j00_c0_0"/>
    <junction id=":j00_11_0" type="internal" x="-2.98" y="1.85" incLanes=":j00_7_0 j10_j00_2" intLanes=":j00_0_0 :j00_3_0"/>
    <junction id=":j01_17_0" type="internal" x="-0.89" y="169.09" incLanes=":j01_3_0 j00_j01_1 j00_j01_2" intLanes=":j01_5_0 :j01_6_0 :j01_7_0 :j01_8_0 :j01_8_1 :j01_12_0 :j01_12_1 :j01_12_2 :j01_15_0 :j01_c0_0 :j01_c1_0"/>
    <junction id=":j01_18_0" type="internal" x="6.10" y="172.50" incLanes=":j01_4_0" intLanes=":j01_8_0 :j01_8_1 :j01_15_0 :j01_c0_0 :j01_c1_0"/>
    <junction id=":j01_19_0" type="internal" x="6.73" y="160.64" incLanes=":j01_6_0 rwj01off_j01_1" intLanes=":j01_1_0 :j01_1_1 :j01_3_0 :j01_8_0 :j01_8_1 :j01_10_0 :j01_11_0 :j01_12_0 :j01_12_1 :j01_12_2 :j01_c1_0 :j01_c2_0"/>
    <junction id=":j01_20_0" type="internal" x="9.00" y="150.40" incLanes=":j01_7_0" intLanes=":j01_3_0 :j01_12_0 :j01_12_1 :j01_12_2 :j01_c1_0 :j01_c2_0"/>
    <junction id=":j01_21_0" type="internal" x="0.89" y="150.45" incLanes=":j01_10_0 j02_j01_1 j02_j01_2" intLanes=":j01_0_0 :j01_1_0 :j01_1_1 :j01_5_0 :j01_6_0 :j01_12_0 :j01_12_1 :j01_12_2 :j01_15_0 :j01_16_0 :j01_c2_0"/>
    <junction id=":j01_22_0" type="internal" x="-5.68" y="147.50" incLanes=":j01_11_0" intLanes=":j01_1_0 :j01_1_1 :j01_6_0 :j01_c2_0"/>
    <junction id=":j01_23_0" type="internal" x="-1.97" y="162.32" incLanes=":j01_15_0 j11_j01_1 j11_j01_2" intLanes=":j01_1_0 :j01_1_1 :j01_3_0 :j01_4_0 :j01_5_0 :j01_8_0 :j01_8_1 :j01_10_0 :j01_c0_0"/>
    <junction id=":j01_24_0" type="internal" x="-10.48" y="164.59" incLanes=":j01_16_0 j11_j01_2" intLanes=":j01_0_0 :j01_5_0 :j01_10_0"/>
    <junction id=":j02_8_0" type="internal" x="6.38" y="320.69" incLanes=":j02_1_0 rwj02off_j02_1" intLanes=":j02_3_0 :j02_5_0 :j02_5_1 :j02_c0_0 :j02_c1_0"/>
    <junction id=":j02_9_0" type="internal" x="9.00" y="313.84" incLanes=":j02_2_0" intLanes=":j02_5_0 :j02_5_1 :j02_c0_0 :j02_c1_0"/>
    <junction id=":j02_10_0" type="internal" x="-5.82" y="310.44" incLanes=":j02_4_0" intLanes=":j02_c1_0"/>
    <junction id=":j02_11_0" type="internal" x="-1.21" y="320.12" incLanes=":j02_7_0 j12_j02_1" intLanes=":j02_0_0 :j02_3_0"/>
    <junction id=":j10_16_0" type="internal" x="150.42" y="5.93" incLanes=":j10_0_0" intLanes=":j10_4_0 :j10_4_1 :j10_10_0 :j10_c0_0 :j10_c2_0"/>
    <junction id=":j10_17_0" type="internal" x="159.31" y="6.38" incLanes=":j10_2_0 rsj10off_j10_1" intLanes=":j10_4_0 :j10_4_1 :j10_6_0 :j10_7_0 :j10_8_0 :j10_8_1 :j10_13_0 :j10_13_1 :j10_15_0 :j10_c0_0 :j10_c1_0"/>
    <junction id=":j10_18_0" type="internal" x="166.16" y="9.00" incLanes=":j10_3_0" intLanes=":j10_8_0 :j10_8_1 :j10_15_0 :j10_c0_0 :j10_c1_0"/>
    <junction id=":j10_19_0" type="internal" x="167.71" y="0.89" incLanes=":j10_6_0 j00_j10_1 j00_j10_2" intLanes=":j10_1_0 :j10_2_0 :j10_8_0 :j10_8_1 :j10_10_0 :j10_11_0 :j10_12_0 :j10_13_0 :j10_13_1 :j10_c1_0"/>
    <junction id=":j10_20_0" type="internal" x="169.56" y="-5.82" incLanes=":j10_7_0" intLanes=":j10_2_0 :j10_13_0 :j10_13_1 :j10_c1_0"/>
    <junction id=":j10_21_0" type="internal" x="157.69" y="-1.55" incLanes=":j10_10_0 j11_j10_1" intLanes=":j10_0_0 :j10_1_0 :j10_4_0 :j10_4_1 :j10_6_0 :j10_13_0 :j10_13_1 :j10_15_0 :j10_c2_0"/>
    <junction id=":j10_22_0" type="internal" x="155.41" y="-10.48" incLanes=":j10_11_0 j11_j10_1" intLanes=":j10_1_0 :j10_6_0 :j10_12_0"/>
    <junction id=":j10_23_0" type="internal" x="152.66" y="-0.89" incLanes=":j10_15_0 j20_j10_1 j20_j10_2" intLanes=":j10_1_0 :j10_2_0 :j10_3_0 :j10_4_0 :j10_4_1 :j10_8_0 :j10_8_1 :j10_10_0 :j10_c0_0 :j10_c2_0"/>
    <junction id=":j11_18_0" type="internal" x="151.00" y="169.60" incLanes=":j11_0_0" intLanes=":j11_5_0 :j11_5_1 :j11_5_2 :j11_12_0 :j11_c0_0 :j11_c3_0"/>
    <junction id=":j11_19_0" type="internal" x="159.11" y="169.09" incLanes=":j11_3_0 j10_j11_1 j10_j11_2" intLanes=":j11_5_0 :j11_5_1 :j11_5_2 :j11_8_0 :j11_9_0 :j11_10_0 :j11_10_1 :j11_14_0 :j11_14_1 :j11_14_2 :j11_17_0 :j11_c0_0 :j11_c1_0"/>
    <junction id=":j11_20_0" type="internal" x="166.10" y="172.50" incLanes=":j11_4_0" intLanes=":j11_10_0 :j11_10_1 :j11_17_0 :j11_c0_0 :j11_c1_0"/>
    <junction id=":j11_21_0" type="internal" x="168.11" y="160.89" incLanes=":j11_8_0 j01_j11_1 j01_j11_2 j01_j11_3" intLanes=":j11_1_0 :j11_1_1 :j11_3_0 :j11_10_0 :j11_10_1 :j11_12_0 :j11_13_0 :j11_14_0 :j11_14_1 :j11_14_2 :j11_c1_0 :j11_c2_0"/>
    <junction id=":j11_22_0" type="internal" x="169.00" y="150.40" incLanes=":j11_9_0" intLanes=":j11_3_0 :j11_14_0 :j11_14_1 :j11_14_2 :j11_c1_0 :j11_c2_0"/>
    <junction id=":j11_23_0" type="internal" x="160.89" y="150.91" incLanes=":j11_12_0 j12_j11_1 j12_j11_2" intLanes=":j11_0_0 :j11_1_0 :j11_1_1 :j11_5_0 :j11_5_1 :j11_5_2 :j11_8_0 :j11_14_0 :j11_14_1 :j11_14_2 :j11_17_0 :j11_c2_0 :j11_c3_0"/>
    <junction id=":j11_24_0" type="internal" x="153.90" y="147.50" incLanes=":j11_13_0" intLanes=":j11_1_0 :j11_1_1 :j11_8_0 :j11_c2_0 :j11_c3_0"/>
    <junction id=":j11_25_0" type="internal" x="151.89" y="159.11" incLanes=":j11_17_0 j21_j11_1 j21_j11_2 j21_j11_3" intLanes=":j11_1_0 :j11_1_1 :j11_3_0 :j11_4_0 :j11_5_0 :j11_5_1 :j11_5_2 :j11_10_0 :j11_10_1 :j11_12_0 :j11_c0_0 :j11_c3_0"/>
    <junction id=":j12_16_0" type="internal" x="167.34" y="320.89" incLanes=":j12_3_0 j02_j12_1 j02_j12_2" intLanes=":j12_5_0 :j12_6_0 :j12_7_0 :j12_8_0 :j12_8_1 :j12_12_0 :j12_12_1 :j12_14_0 :j12_c0_0 :j12_c1_0"/>
    <junction id=":j12_17_0" type="internal" x="169.58" y="314.07" incLanes=":j12_4_0" intLanes=":j12_8_0 :j12_8_1 :j12_14_0 :j12_c0_0 :j12_c1_0"/>
    <junction id=":j12_18_0" type="internal" x="160.69" y="313.62" incLanes=":j12_6_0 rnj12off_j12_1" intLanes=":j12_1_0 :j12_1_1 :j12_3_0 :j12_8_0 :j12_8_1 :j12_10_0 :j12_11_0 :j12_12_0 :j12_12_1 :j12_c1_0 :j12_c2_0"/>
    <junction id=":j12_19_0" type="internal" x="153.84" y="311.00" incLanes=":j12_7_0" intLanes=":j12_3_0 :j12_12_0 :j12_12_1 :j12_c1_0 :j12_c2_0"/>
    <junction id=":j12_20_0" type="internal" x="152.29" y="319.11" incLanes=":j12_10_0 j22_j12_1 j22_j12_2" intLanes=":j12_0_0 :j12_1_0 :j12_1_1 :j12_5_0 :j12_6_0 :j12_12_0 :j12_12_1 :j12_14_0 :j12_15_0 :j12_c2_0"/>
    <junction id=":j12_21_0" type="internal" x="150.44" y="325.82" incLanes=":j12_11_0" intLanes=":j12_1_0 :j12_1_1 :j12_6_0 :j12_c2_0"/>
    <junction id=":j12_22_0" type="internal" x="162.31" y="321.55" incLanes=":j12_14_0 j11_j12_1" intLanes=":j12_1_0 :j12_1_1 :j12_3_0 :j12_4_0 :j12_5_0 :j12_8_0 :j12_8_1 :j12_10_0 :j12_c0_0"/>
    <junction id=":j12_23_0" type="internal" x="164.59" y="330.48" incLanes=":j12_15_0 j11_j12_1" intLanes=":j12_0_0 :j12_5_0 :j12_10_0"/>
    <junction id=":j20_16_0" type="internal" x="310.42" y="5.93" incLanes=":j20_0_0" intLanes=":j20_4_0 :j20_4_1 :j20_10_0 :j20_c0_0 :j20_c2_0"/>
    <junction id=":j20_17_0" type="internal" x="319.31" y="6.38" incLanes=":j20_2_0 rsj20off_j20_1" intLanes=":j20_4_0 :j20_4_1 :j20_6_0 :j20_7_0 :j20_8_0 :j20_8_1 :j20_13_0 :j20_13_1 :j20_15_0 :j20_c0_0 :j20_c1_0"/>
    <junction id=":j20_18_0" type="internal" x="326.16" y="9.00" incLanes=":j20_3_0" intLanes=":j20_8_0 :j20_8_1 :j20_15_0 :j20_c0_0 :j20_c1_0"/>
    <junction id=":j20_19_0" type="internal" x="327.71" y="0.89" incLanes=":j20_6_0 j10_j20_1 j10_j20_2" intLanes=":j20_1_0 :j20_2_0 :j20_8_0 :j20_8_1 :j20_10_0 :j20_11_0 :j20_12_0 :j20_13_0 :j20_13_1 :j20_c1_0"/>
    <junction id=":j20_20_0" type="internal" x="329.56" y="-5.82" incLanes=":j20_7_0" intLanes=":j20_2_0 :j20_13_0 :j20_13_1 :j20_c1_0"/>
    <junction id=":j20_21_0" type="internal" x="317.69" y="-1.55" incLanes=":j20_10_0 j21_j20_1" intLanes=":j20_0_0 :j20_1_0 :j20_4_0 :j20_4_1 :j20_6_0 :j20_13_0 :j20_13_1 :j20_15_0 :j20_c2_0"/>
    <junction id=":j20_22_0" type="internal" x="315.41" y="-10.48" incLanes=":j20_11_0 j21_j20_1" intLanes=":j20_1_0 :j20_6_0 :j20_12_0"/>
    <junction id=":j20_23_0" type="internal" x="312.66" y="-0.89" incLanes=":j20_15_0 j30_j20_1 j30_j20_2" intLanes=":j20_1_0 :j20_2_0 :j20_3_0 :j20_4_0 :j20_4_1 :j20_8_0 :j20_8_1 :j20_10_0 :j20_c0_0 :j20_c2_0"/>
    <junction id=":j21_18_0" type="internal" x="311.00" y="169.60" incLanes=":j21_0_0" intLanes=":j21_5_0 :j21_5_1 :j21_5_2 :j21_12_0 :j21_c0_0 :j21_c3_0"/>
    <junction id=":j21_19_0" type="internal" x="319.11" y="169.09" incLanes=":j21_3_0 j20_j21_1 j20_j21_2" intLanes=":j21_5_0 :j21_5_1 :j21_5_2 :j21_8_0 :j21_9_0 :j21_10_0 :j21_10_1 :j21_14_0 :j21_14_1 :j21_14_2 :j21_17_0 :j21_c0_0 :j21_c1_0"/>
    <junction id=":j21_20_0" type="internal" x="326.10" y="172.50" incLanes=":j21_4_0" intLanes=":j21_10_0 :j21_10_1 :j21_17_0 :j21_c0_0 :j21_c1_0"/>
    <junction id=":j21_21_0" type="internal" x="328.11" y="160.89" incLanes=":j21_8_0 j11_j21_1 j11_j21_2 j11_j21_3" intLanes=":j21_1_0 :j21_1_1 :j21_3_0 :j21_10_0 :j21_10_1 :j21_12_0 :j21_13_0 :j21_14_0 :j21_14_1 :j21_14_2 :j21_c1_0 :j21_c2_0"/>
    <junction id=":j21_22_0" type="internal" x="329.00" y="150.40" incLanes=":j21_9_0" intLanes=":j21_3_0 :j21_14_0 :j21_14_1 :j21_14_2 :j21_c1_0 :j21_c2_0"/>
    <junction id=":j21_23_0" type="internal" x="320.89" y="150.91" incLanes=":j21_12_0 j22_j21_1 j22_j21_2" intLanes=":j21_0_0 :j21_1_0 :j21_1_1 :j21_5_0 :j21_5_1 :j21_5_2 :j21_8_0 :j21_14_0 :j21_14_1 :j21_14_2 :j21_17_0 :j21_c2_0 :j21_c3_0"/>
    <junction id=":j21_24_0" type="internal" x="313.90" y="147.50" incLanes=":j21_13_0" intLanes=":j21_1_0 :j21_1_1 :j21_8_0 :j21_c2_0 :j21_c3_0"/>
    <junction id=":j21_25_0" type="internal" x="311.89" y="159.11" incLanes=":j21_17_0 j31_j21_1 j31_j21_2 j31_j21_3" intLanes=":j21_1_0 :j21_1_1 :j21_3_0 :j21_4_0 :j21_5_0 :j21_5_1 :j21_5_2 :j21_10_0 :j21_10_1 :j21_12_0 :j21_c0_0 :j21_c3_0"/>
    <junction id=":j22_16_0" type="internal" x="327.34" y="320.89" incLanes=":j22_3_0 j12_j22_1 j12_j22_2" intLanes=":j22_5_0 :j22_6_0 :j22_7_0 :j22_8_0 :j22_8_1 :j22_12_0 :j22_12_1 :j22_14_0 :j22_c0_0 :j22_c1_0"/>
    <junction id=":j22_17_0" type="internal" x="329.58" y="314.07" incLanes=":j22_4_0" intLanes=":j22_8_0 :j22_8_1 :j22_14_0 :j22_c0_0 :j22_c1_0"/>
    <junction id=":j22_18_0" type="internal" x="320.69" y="313.62" incLanes=":j22_6_0 rnj22off_j22_1" intLanes=":j22_1_0 :j22_1_1 :j22_3_0 :j22_8_0 :j22_8_1 :j22_10_0 :j22_11_0 :j22_12_0 :j22_12_1 :j22_c1_0 :j22_c2_0"/>
    <junction id=":j22_19_0" type="internal" x="313.84" y="311.00" incLanes=":j22_7_0" intLanes=":j22_3_0 :j22_12_0 :j22_12_1 :j22_c1_0 :j22_c2_0"/>
    <junction id=":j22_20_0" type="internal" x="312.29" y="319.11" incLanes=":j22_10_0 j32_j22_1 j32_j22_2" intLanes=":j22_0_0 :j22_1_0 :j22_1_1 :j22_5_0 :j22_6_0 :j22_12_0 :j22_12_1 :j22_14_0 :j22_15_0 :j22_c2_0"/>
    <junction id=":j22_21_0" type="internal" x="310.44" y="325.82" incLanes=":j22_11_0" intLanes=":j22_1_0 :j22_1_1 :j22_6_0 :j22_c2_0"/>
    <junction id=":j22_22_0" type="internal" x="322.31" y="321.55" incLanes=":j22_14_0 j21_j22_1" intLanes=":j22_1_0 :j22_1_1 :j22_3_0 :j22_4_0 :j22_5_0 :j22_8_0 :j22_8_1 :j22_10_0 :j22_c0_0"/>
    <junction id=":j22_23_0" type="internal" x="324.59" y="330.48" incLanes=":j22_15_0 j21_j22_1" intLanes=":j22_0_0 :j22_5_0 :j22_10_0"/>
    <junction id=":j30_8_0" type="internal" x="471.00" y="6.16" incLanes=":j30_0_0" intLanes=":j30_3_0 :j30_3_1 :j30_c0_0 :j30_c1_0"/>
    <junction id=":j30_9_0" type="internal" x="485.82" y="9.56" incLanes=":j30_2_0" intLanes=":j30_c0_0"/>
    <junction id=":j30_10_0" type="internal" x="481.21" y="-0.12" incLanes=":j30_5_0 j20_j30_1" intLanes=":j30_1_0 :j30_6_0"/>
    <junction id=":j30_11_0" type="internal" x="473.62" y="-0.69" incLanes=":j30_7_0 rej30off_j30_1" intLanes=":j30_1_0 :j30_3_0 :j30_3_1 :j30_c0_0 :j30_c1_0"/>
    <junction id=":j31_17_0" type="internal" x="471.00" y="169.60" incLanes=":j31_0_0" intLanes=":j31_5_0 :j31_5_1 :j31_5_2 :j31_13_0 :j31_c0_0 :j31_c2_0"/>
    <junction id=":j31_18_0" type="internal" x="479.11" y="169.55" incLanes=":j31_3_0 j30_j31_1 j30_j31_2" intLanes=":j31_5_0 :j31_5_1 :j31_5_2 :j31_8_0 :j31_9_0 :j31_10_0 :j31_11_0 :j31_11_1 :j31_15_0 :j31_16_0 :j31_c0_0"/>
    <junction id=":j31_19_0" type="internal" x="485.68" y="172.50" incLanes=":j31_4_0" intLanes=":j31_11_0 :j31_11_1 :j31_16_0 :j31_c0_0"/>
    <junction id=":j31_20_0" type="internal" x="481.97" y="157.68" incLanes=":j31_8_0 j21_j31_1 j21_j31_2" intLanes=":j31_1_0 :j31_1_1 :j31_3_0 :j31_11_0 :j31_11_1 :j31_13_0 :j31_14_0 :j31_15_0 :j31_c1_0"/>
    <junction id=":j31_21_0" type="internal" x="490.48" y="155.41" incLanes=":j31_9_0 j21_j31_2" intLanes=":j31_3_0 :j31_10_0 :j31_15_0"/>
    <junction id=":j31_22_0" type="internal" x="480.89" y="150.91" incLanes=":j31_13_0 j32_j31_1 j32_j31_2" intLanes=":j31_0_0 :j31_1_0 :j31_1_1 :j31_5_0 :j31_5_1 :j31_5_2 :j31_8_0 :j31_15_0 :j31_16_0 :j31_c1_0 :j31_c2_0"/>
    <junction id=":j31_23_0" type="internal" x="473.90" y="147.50" incLanes=":j31_14_0" intLanes=":j31_1_0 :j31_1_1 :j31_8_0 :j31_c1_0 :j31_c2_0"/>
    <junction id=":j31_24_0" type="internal" x="473.27" y="159.36" incLanes=":j31_16_0 rej31off_j31_1" intLanes=":j31_1_0 :j31_1_1 :j31_3_0 :j31_4_0 :j31_5_0 :j31_5_1 :j31_5_2 :j31_11_0 :j31_11_1 :j31_13_0 :j31_c0_0 :j31_c2_0"/>
    <junction id=":j32_8_0" type="internal" x="480.03" y="319.58" incLanes=":j32_2_0 j22_j32_2" intLanes=":j32_5_0 :j32_7_0 :j32_c0_0"/>
    <junction id=":j32_9_0" type="internal" x="482.98" y="318.15" incLanes=":j32_3_0 j22_j32_2" intLanes=":j32_4_0 :j32_7_0"/>
    <junction id=":j32_10_0" type="internal" x="471.00" y="321.16" incLanes=":j32_5_0" intLanes=":j32_0_0 :j32_0_1 :j32_2_0 :j32_7_0 :j32_c0_0 :j32_c1_0"/>
    <junction id=":j32_11_0" type="internal" x="474.07" y="310.42" incLanes=":j32_6_0" intLanes=":j32_c0_0 :j32_c1_0"/>

    <connection from="j00_j01" to="j01_j11" fromLane="1" toLane="1" via=":j01_7_0" tl="j01" linkIndex="7" dir="r" state="o"/>
    <connection from="j00_j01" to="j01_j02" fromLane="1" toLane="1" via=":j01_8_0" tl="j01" linkIndex="8" dir="s" state="o"/>
    <connection from="j00_j01" to="j01_j02" fromLane="2" toLane="2" via=":j01_8_1" tl="j01" linkIndex="9" dir="s" state="o"/>
    <connection from="j00_j01" to="j01_rwj01on" fromLane="2" toLane="1" via=":j01_10_0" tl="j01" linkIndex="10" dir="l" state="o"/>
    <connection from="j00_j10" to="j10_rsj10on" fromLane="1" toLane="1" via=":j10_12_0" tl="j10" linkIndex="12" dir="r" state="o"/>
    <connection from="j00_j10" to="j10_j20" fromLane="1" toLane="1" via=":j10_13_0" tl="j10" linkIndex="13" dir="s" state="o"/>
    <connection from="j00_j10" to="j10_j20" fromLane="2" toLane="2" via=":j10_13_1" tl="j10" linkIndex="14" dir="s" state="o"/>
    <connection from="j00_j10" to="j10_j11" fromLane="2" toLane="2" via=":j10_15_0" tl="j10" linkIndex="15" dir="l" state="o"/>
    <connection from="j00_rwj00on" to="rwj00on_rwj01off" fromLane="1" toLane="0" via=":rwj00on_0_0" dir="r" state="m"/>
    <connection from="j01_j00" to="j00_rwj00on" fromLane="1" toLane="1" via=":j00_0_0" tl="j00" linkIndex="0" dir="r" state="o"/>
    <connection from="j01_j00" to="j00_j10" fromLane="2" toLane="2" via=":j00_1_0" tl="j00" linkIndex="1" dir="l" state="o"/>
    <connection from="j01_j02" to="j02_j12" fromLane="1" toLane="1" via=":j02_2_0" tl="j02" linkIndex="2" dir="r" state="o"/>
    <connection from="j01_j02" to="j02_rwj02on" fromLane="2" toLane="1" via=":j02_3_0" tl="j02" linkIndex="3" dir="l" state="o"/>
    <connection from="j01_j11" to="j11_j10" fromLane="1" toLane="1" via=":j11_13_0" tl="j11" linkIndex="13" dir="r" state="o"/>
    <connection from="j01_j11" to="j11_j21" fromLane="1" toLane="1" via=":j11_14_0" tl="j11" linkIndex="14" dir="s" state="o"/>
    <connection from="j01_j11" to="j11_j21" fromLane="2" toLane="2" via=":j11_14_1" tl="j11" linkIndex="15" dir="s" state="o"/>
    <connection from="j01_j11" to="j11_j21" fromLane="3" toLane="3" via=":j11_14_2" tl="j11" linkIndex="16" dir="s" state="o"/>
    <connection from="j01_j11" to="j11_j12" fromLane="3" toLane="2" via=":j11_17_0" tl="j11" linkIndex="17" dir="l" state="o"/>
    <connection from="j01_rwj01on" to="rwj01on_rwj02off" fromLane="1" toLane="0" via=":rwj01on_0_0" dir="r" state="m"/>
    <connection from="j02_j01" to="j01_rwj01on" fromLane="1" toLane="1" via=":j01_0_0" tl="j01" linkIndex="0" dir="r" state="o"/>
    <connection from="j02_j01" to="j01_j00" fromLane="1" toLane="1" via=":j01_1_0" tl="j01" linkIndex="1" dir="s" state="o"/>
    <connection from="j02_j01" to="j01_j00" fromLane="2" toLane="2" via=":j01_1_1" tl="j01" linkIndex="2" dir="s" state="o"/>
    <connection from="j02_j01" to="j01_j11" fromLane="2" toLane="3" via=":j01_3_0" tl="j01" linkIndex="3" dir="l" state="o"/>
    <connection from="j02_j12" to="j12_j11" fromLane="1" toLane="1" via=":j12_7_0" tl="j12" linkIndex="7" dir="r" state="o"/>
    <connection from="j02_j12" to="j12_j22" fromLane="1" toLane="1" via=":j12_8_0" tl="j12" linkIndex="8" dir="s" state="o"/>
    <connection from="j02_j12" to="j12_j22" fromLane="2" toLane="2" via=":j12_8_1" tl="j12" linkIndex="9" dir="s" state="o"/>
    <connection from="j02_j12" to="j12_rnj12on" fromLane="2" toLane="1" via=":j12_10_0" tl="j12" linkIndex="10" dir="l" state="o"/>
    <connection from="j02_rwj02on" to="rwj02on_rc_nw" fromLane="1" toLane="0" via=":rwj02on_0_0" dir="r" state="m"/>
    <connection from="j10_j00" to="j00_j01" fromLane="1" toLane="1" via=":j00_2_0" tl="j00" linkIndex="2" dir="r" state="o"/>
    <connection from="j10_j00" to="j00_rwj00on" fromLane="2" toLane="1" via=":j00_3_0" tl="j00" linkIndex="3" dir="s" state="o"/>
    <connection from="j10_j11" to="j11_j21" fromLane="1" toLane="1" via=":j11_9_0" tl="j11" linkIndex="9" dir="r" state="o"/>
    <connection from="j10_j11" to="j11_j12" fromLane="1" toLane="1" via=":j11_10_0" tl="j11" linkIndex="10" dir="s" state="o"/>
    <connection from="j10_j11" to="j11_j12" fromLane="2" toLane="2" via=":j11_10_1" tl="j11" linkIndex="11" dir="s" state="o"/>
    <connection from="j10_j11" to="j11_j01" fromLane="2" toLane="3" via=":j11_12_0" tl="j11" linkIndex="12" dir="l" state="o"/>
    <connection from="j10_j20" to="j20_rsj20on" fromLane="1" toLane="1" via=":j20_12_0" tl="j20" linkIndex="12" dir="r" state="o"/>
    <connection from="j10_j20" to="j20_j30" fromLane="1" toLane="1" via=":j20_13_0" tl="j20" linkIndex="13" dir="s" state="o"/>
    <connection from="j10_j20" to="j20_j30" fromLane="2" toLane="2" via=":j20_13_1" tl="j20" linkIndex="14" dir="s" state="o"/>
    <connection from="j10_j20" to="j20_j21" fromLane="2" toLane="2" via=":j20_15_0" tl="j20" linkIndex="15" dir="l" state="o"/>
    <connection from="j10_rsj10on" to="rsj10on_rc_sw" fromLane="1" toLane="0" via=":rsj10on_0_0" dir="r" state="m"/>
    <connection from="j11_j01" to="j01_j02" fromLane="1" toLane="1" via=":j01_4_0" tl="j01" linkIndex="4" dir="r" state="o"/>
    <connection from="j11_j01" to="j01_rwj01on" fromLane="2" toLane="1" via=":j01_5_0" tl="j01" linkIndex="5" dir="s" state="o"/>
    <connection from="j11_j01" to="j01_j00" fromLane="3" toLane="2" via=":j01_6_0" tl="j01" linkIndex="6" dir="l" state="o"/>
    <connection from="j11_j10" to="j10_j00" fromLane="1" toLane="1" via=":j10_0_0" tl="j10" linkIndex="0" dir="r" state="o"/>
    <connection from="j11_j10" to="j10_rsj10on" fromLane="1" toLane="1" via=":j10_1_0" tl="j10" linkIndex="1" dir="s" state="o"/>
    <connection from="j11_j10" to="j10_j20" fromLane="2" toLane="2" via=":j10_2_0" tl="j10" linkIndex="2" dir="l" state="o"/>
    <connection from="j11_j12" to="j12_j22" fromLane="1" toLane="1" via=":j12_4_0" tl="j12" linkIndex="4" dir="r" state="o"/>
    <connection from="j11_j12" to="j12_rnj12on" fromLane="1" toLane="1" via=":j12_5_0" tl="j12" linkIndex="5" dir="s" state="o"/>
    <connection from="j11_j12" to="j12_j02" fromLane="2" toLane="2" via=":j12_6_0" tl="j12" linkIndex="6" dir="l" state="o"/>
    <connection from="j11_j21" to="j21_j20" fromLane="1" toLane="1" via=":j21_13_0" tl="j21" linkIndex="13" dir="r" state="o"/>
    <connection from="j11_j21" to="j21_j31" fromLane="1" toLane="1" via=":j21_14_0" tl="j21" linkIndex="14" dir="s" state="o"/>
    <connection from="j11_j21" to="j21_j31" fromLane="2" toLane="2" via=":j21_14_1" tl="j21" linkIndex="15" dir="s" state="o"/>
    <connection from="j11_j21" to="j21_j31" fromLane="3" toLane="3" via=":j21_14_2" tl="j21" linkIndex="16" dir="s" state="o"/>
    <connection from="j11_j21" to="j21_j22" fromLane="3" toLane="2" via=":j21_17_0" tl="j21" linkIndex="17" dir="l" state="o"/>
    <connection from="j12_j02" to="j02_rwj02on" fromLane="1" toLane="1" via=":j02_0_0" tl="j02" linkIndex="0" dir="s" state="o"/>
    <connection from="j12_j02" to="j02_j01" fromLane="2" toLane="2" via=":j02_1_0" tl="j02" linkIndex="1" dir="l" state="o"/>
    <connection from="j12_j11" to="j11_j01" fromLane="1" toLane="1" via=":j11_0_0" tl="j11" linkIndex="0" dir="r" state="o"/>
    <connection from="j12_j11" to="j11_j10" fromLane="1" toLane="1" via=":j11_1_0" tl="j11" linkIndex="1" dir="s" state="o"/>
    <connection from="j12_j11" to="j11_j10" fromLane="2" toLane="2" via=":j11_1_1" tl="j11" linkIndex="2" dir="s" state="o"/>
    <connection from="j12_j11" to="j11_j21" fromLane="2" toLane="3" via=":j11_3_0" tl="j11" linkIndex="3" dir="l" state="o"/>
    <connection from="j12_j22" to="j22_j21" fromLane="1" toLane="1" via=":j22_7_0" tl="j22" linkIndex="7" dir="r" state="o"/>
    <connection from="j12_j22" to="j22_j32" fromLane="1" toLane="1" via=":j22_8_0" tl="j22" linkIndex="8" dir="s" state="o"/>
    <connection from="j12_j22" to="j22_j32" fromLane="2" toLane="2" via=":j22_8_1" tl="j22" linkIndex="9" dir="s" state="o"/>
    <connection from="j12_j22" to="j22_rnj22on" fromLane="2" toLane="1" via=":j22_10_0" tl="j22" linkIndex="10" dir="l" state="o"/>
    <connection from="j12_rnj12on" to="rnj12on_rnj22off" fromLane="1" toLane="0" via=":rnj12on_0_0" dir="r" state="m"/>
    <connection from="j20_j10" to="j10_j11" fromLane="1" toLane="1" via=":j10_3_0" tl="j10" linkIndex="3" dir="r" state="o"/>
    <connection from="j20_j10" to="j10_j00" fromLane="1" toLane="1" via=":j10_4_0" tl="j10" linkIndex="4" dir="s" state="o"/>
    <connection from="j20_j10" to="j10_j00" fromLane="2" toLane="2" via=":j10_4_1" tl="j10" linkIndex="5" dir="s" state="o"/>
    <connection from="j20_j10" to="j10_rsj10on" fromLane="2" toLane="1" via=":j10_6_0" tl="j10" linkIndex="6" dir="l" state="o"/>
    <connection from="j20_j21" to="j21_j31" fromLane="1" toLane="1" via=":j21_9_0" tl="j21" linkIndex="9" dir="r" state="o"/>
    <connection from="j20_j21" to="j21_j22" fromLane="1" toLane="1" via=":j21_10_0" tl="j21" linkIndex="10" dir="s" state="o"/>
    <connection from="j20_j21" to="j21_j22" fromLane="2" toLane="2" via=":j21_10_1" tl="j21" linkIndex="11" dir="s" state="o"/>
    <connection from="j20_j21" to="j21_j11" fromLane="2" toLane="3" via=":j21_12_0" tl="j21" linkIndex="12" dir="l" state="o"/>
    <connection from="j20_j30" to="j30_rej30on" fromLane="1" toLane="1" via=":j30_6_0" tl="j30" linkIndex="6" dir="s" state="o"/>
    <connection from="j20_j30" to="j30_j31" fromLane="2" toLane="2" via=":j30_7_0" tl="j30" linkIndex="7" dir="l" state="o"/>
    <connection from="j20_rsj20on" to="rsj20on_rsj10off" fromLane="1" toLane="0" via=":rsj20on_0_0" dir="r" state="m"/>
    <connection from="j21_j11" to="j11_j12" fromLane="1" toLane="1" via=":j11_4_0" tl="j11" linkIndex="4" dir="r" state="o"/>
    <connection from="j21_j11" to="j11_j01" fromLane="1" toLane="1" via=":j11_5_0" tl="j11" linkIndex="5" dir="s" state="o"/>
    <connection from="j21_j11" to="j11_j01" fromLane="2" toLane="2" via=":j11_5_1" tl="j11" linkIndex="6" dir="s" state="o"/>
    <connection from="j21_j11" to="j11_j01" fromLane="3" toLane="3" via=":j11_5_2" tl="j11" linkIndex="7" dir="s" state="o"/>
    <connection from="j21_j11" to="j11_j10" fromLane="3" toLane="2" via=":j11_8_0" tl="j11" linkIndex="8" dir="l" state="o"/>
    <connection from="j21_j20" to="j20_j10" fromLane="1" toLane="1" via=":j20_0_0" tl="j20" linkIndex="0" dir="r" state="o"/>
    <connection from="j21_j20" to="j20_rsj20on" fromLane="1" toLane="1" via=":j20_1_0" tl="j20" linkIndex="1" dir="s" state="o"/>
    <connection from="j21_j20" to="j20_j30" fromLane="2" toLane="2" via=":j20_2_0" tl="j20" linkIndex="2" dir="l" state="o"/>
    <connection from="j21_j22" to="j22_j32" fromLane="1" toLane="1" via=":j22_4_0" tl="j22" linkIndex="4" dir="r" state="o"/>
    <connection from="j21_j22" to="j22_rnj22on" fromLane="1" toLane="1" via=":j22_5_0" tl="j22" linkIndex="5" dir="s" state="o"/>
    <connection from="j21_j22" to="j22_j12" fromLane="2" toLane="2" via=":j22_6_0" tl="j22" linkIndex="6" dir="l" state="o"/>
    <connection from="j21_j31" to="j31_j30" fromLane="1" toLane="1" via=":j31_14_0" tl="j31" linkIndex="14" dir="r" state="o"/>
    <connection from="j21_j31" to="j31_rej31on" fromLane="2" toLane="1" via=":j31_15_0" tl="j31" linkIndex="15" dir="s" state="o"/>
    <connection from="j21_j31" to="j31_j32" fromLane="3" toLane="2" via=":j31_16_0" tl="j31" linkIndex="16" dir="l" state="o"/>
    <connection from="j22_j12" to="j12_rnj12on" fromLane="1" toLane="1" via=":j12_0_0" tl="j12" linkIndex="0" dir="r" state="o"/>
    <connection from="j22_j12" to="j12_j02" fromLane="1" toLane="1" via=":j12_1_0" tl="j12" linkIndex="1" dir="s" state="o"/>
    <connection from="j22_j12" to="j12_j02" fromLane="2" toLane="2" via=":j12_1_1" tl="j12" linkIndex="2" dir="s" state="o"/>
    <connection from="j22_j12" to="j12_j11" fromLane="2" toLane="2" via=":j12_3_0" tl="j12" linkIndex="3" dir="l" state="o"/>
    <connection from="j22_j21" to="j21_j11" fromLane="1" toLane="1" via=":j21_0_0" tl="j21" linkIndex="0" dir="r" state="o"/>
    <connection from="j22_j21" to="j21_j20" fromLane="1" toLane="1" via=":j21_1_0" tl="j21" linkIndex="1" dir="s" state="o"/>
    <connection from="j22_j21" to="j21_j20" fromLane="2" toLane="2" via=":j21_1_1" tl="j21" linkIndex="2" dir="s" state="o"/>
    <connection from="j22_j21" to="j21_j31" fromLane="2" toLane="3" via=":j21_3_0" tl="j21" linkIndex="3" dir="l" state="o"/>
    <connection from="j22_j32" to="j32_j31" fromLane="1" toLane="1" via=":j32_6_0" tl="j32" linkIndex="6" dir="r" state="o"/>
    <connection from="j22_j32" to="j32_rej32on" fromLane="2" toLane="1" via=":j32_7_0" tl="j32" linkIndex="7" dir="s" state="o"/>
    <connection from="j22_rnj22on" to="rnj22on_rc_ne" fromLane="1" toLane="0" via=":rnj22on_0_0" dir="r" state="m"/>
    <connection from="j30_j20" to="j20_j21" fromLane="1" toLane="1" via=":j20_3_0" tl="j20" linkIndex="3" dir="r" state="o"/>
    <connection from="j30_j20" to="j20_j10" fromLane="1" toLane="1" via=":j20_4_0" tl="j20" linkIndex="4" dir="s" state="o"/>
    <connection from="j30_j20" to="j20_j10" fromLane="2" toLane="2" via=":j20_4_1" tl="j20" linkIndex="5" dir="s" state="o"/>
    <connection from="j30_j20" to="j20_rsj20on" fromLane="2" toLane="1" via=":j20_6_0" tl="j20" linkIndex="6" dir="l" state="o"/>
    <connection from="j30_j31" to="j31_rej31on" fromLane="1" toLane="1" via=":j31_10_0" tl="j31" linkIndex="10" dir="r" state="o"/>
    <connection from="j30_j31" to="j31_j32" fromLane="1" toLane="1" via=":j31_11_0" tl="j31" linkIndex="11" dir="s" state="o"/>
    <connection from="j30_j31" to="j31_j32" fromLane="2" toLane="2" via=":j31_11_1" tl="j31" linkIndex="12" dir="s" state="o"/>
    <connection from="j30_j31" to="j31_j21" fromLane="2" toLane="3" via=":j31_13_0" tl="j31" linkIndex="13" dir="l" state="o"/>
    <connection from="j30_rej30on" to="rej30on_rc_se" fromLane="1" toLane="0" via=":rej30on_2_0" dir="r" state="m"/>
    <connection from="j31_j21" to="j21_j22" fromLane="1" toLane="1" via=":j21_4_0" tl="j21" linkIndex="4" dir="r" state="o"/>
    <connection from="j31_j21" to="j21_j11" fromLane="1" toLane="1" via=":j21_5_0" tl="j21" linkIndex="5" dir="s" state="o"/>
    <connection from="j31_j21" to="j21_j11" fromLane="2" toLane="2" via=":j21_5_1" tl="j21" linkIndex="6" dir="s" state="o"/>
    <connection from="j31_j21" to="j21_j11" fromLane="3" toLane="3" via=":j21_5_2" tl="j21" linkIndex="7" dir="s" state="o"/>
    <connection from="j31_j21" to="j21_j20" fromLane="3" toLane="2" via=":j21_8_0" tl="j21" linkIndex="8" dir="l" state="o"/>
    <connection from="j31_j30" to="j30_j20" fromLane="1" toLane="1" via=":j30_0_0" tl="j30" linkIndex="0" dir="r" state="o"/>
    <connection from="j31_j30" to="j30_rej30on" fromLane="2" toLane="1" via=":j30_1_0" tl="j30" linkIndex="1" dir="l" state="o"/>
    <connection from="j31_j32" to="j32_rej32on" fromLane="1" toLane="1" via=":j32_4_0" tl="j32" linkIndex="4" dir="r" state="o"/>
    <connection from="j31_j32" to="j32_j22" fromLane="2" toLane="2" via=":j32_5_0" tl="j32" linkIndex="5" dir="l" state="o"/>
    <connection from="j31_rej31on" to="rej31on_rej30off" fromLane="1" toLane="0" via=":rej31on_2_0" dir="r" state="m"/>
    <connection from="j32_j22" to="j22_rnj22on" fromLane="1" toLane="1" via=":j22_0_0" tl="j22" linkIndex="0" dir="r" state="o"/>
    <connection from="j32_j22" to="j22_j12" fromLane="1" toLane="1" via=":j22_1_0" tl="j22" linkIndex="1" dir="s" state="o"/>
    <connection from="j32_j22" to="j22_j12" fromLane="2" toLane="2" via=":j22_1_1" tl="j22" linkIndex="2" dir="s" state="o"/>
    <connection from="j32_j22" to="j22_j21" fromLane="2" toLane="2" via=":j22_3_0" tl="j22" linkIndex="3" dir="l" state="o"/>
    <connection from="j32_j31" to="j31_j21" fromLane="1" toLane="1" via=":j31_0_0" tl="j31" linkIndex="0" dir="r" state="o"/>
    <connection from="j32_j31" to="j31_j30" fromLane="1" toLane="1" via=":j31_1_0" tl="j31" linkIndex="1" dir="s" state="o"/>
    <connection from="j32_j31" to="j31_j30" fromLane="2" toLane="2" via=":j31_1_1" tl="j31" linkIndex="2" dir="s" state="o"/>
    <connection from="j32_j31" to="j31_rej31on" fromLane="2" toLane="1" via=":j31_3_0" tl="j31" linkIndex="3" dir="l" state="o"/>
    <connection from="j32_rej32on" to="rej32on_rej31off" fromLane="1" toLane="0" via=":rej32on_2_0" dir="r" state="m"/>
    <connection from="rc_ne_rej32off" to="rej32off_j32" fromLane="0" toLane="1" via=":rej32off_0_0" dir="r" state="M"/>
    <connection from="rc_ne_rej32off" to="rej32off_rej32on" fromLane="0" toLane="0" via=":rej32off_1_0" dir="s" state="M"/>
    <connection from="rc_ne_rej32off" to="rej32off_rej32on" fromLane="1" toLane="1" via=":rej32off_1_1" dir="s" state="M"/>
    <connection from="rc_nw_rnj12off" to="rnj12off_j12" fromLane="0" toLane="1" via=":rnj12off_0_0" dir="r" state="M"/>
    <connection from="rc_nw_rnj12off" to="rnj12off_rnj12on" fromLane="0" toLane="0" via=":rnj12off_1_0" dir="s" state="M"/>
    <connection from="rc_nw_rnj12off" to="rnj12off_rnj12on" fromLane="1" toLane="1" via=":rnj12off_1_1" dir="s" state="M"/>
    <connection from="rc_se_rsj20off" to="rsj20off_j20" fromLane="0" toLane="1" via=":rsj20off_0_0" dir="r" state="M"/>
    <connection from="rc_se_rsj20off" to="rsj20off_rsj20on" fromLane="0" toLane="0" via=":rsj20off_1_0" dir="s" state="M"/>
    <connection from="rc_se_rsj20off" to="rsj20off_rsj20on" fromLane="1" toLane="1" via=":rsj20off_1_1" dir="s" state="M"/>
    <connection from="rc_sw_rwj00off" to="rwj00off_j00" fromLane="0" toLane="1" via=":rwj00off_0_0" dir="r" state="M"/>
    <connection from="rc_sw_rwj00off" to="rwj00off_rwj00on" fromLane="0" toLane="0" via=":rwj00off_1_0" dir="s" state="M"/>
    <connection from="rc_sw_rwj00off" to="rwj00off_rwj00on" fromLane="1" toLane="1" via=":rwj00off_1_1" dir="s" state="M"/>
    <connection from="rej30off_j30" to="j30_j31" fromLane="1" toLane="1" via=":j30_2_0" tl="j30" linkIndex="2" dir="r" state="o"/>
    <connection from="rej30off_j30" to="j30_j20" fromLane="1" toLane="1" via=":j30_3_0" tl="j30" linkIndex="3" dir="s" state="o"/>
    <connection from="rej30off_j30" to="j30_j20" fromLane="1" toLane="2" via=":j30_3_1" tl="j30" linkIndex="4" dir="s" state="o"/>
    <connection from="rej30off_j30" to="j30_rej30on" fromLane="1" toLane="1" via=":j30_5_0" tl="j30" linkIndex="5" dir="l" state="o"/>
    <connection from="rej30off_rej30on" to="rej30on_rc_se" fromLane="0" toLane="0" via=":rej30on_0_0" dir="s" state="M"/>
    <connection from="rej30off_rej30on" to="rej30on_rc_se" fromLane="1" toLane="1" via=":rej30on_0_1" dir="s" state="M"/>
    <connection from="rej30on_rc_se" to="rc_se_rsj20off" fromLane="0" toLane="0" via=":rc_se_0_0" dir="r" state="M"/>
    <connection from="rej30on_rc_se" to="rc_se_rsj20off" fromLane="1" toLane="1" via=":rc_se_0_1" dir="r" state="M"/>
    <connection from="rej31off_j31" to="j31_j32" fromLane="1" toLane="1" via=":j31_4_0" tl="j31" linkIndex="4" dir="r" state="o"/>
    <connection from="rej31off_j31" to="j31_j21" fromLane="1" toLane="1" via=":j31_5_0" tl="j31" linkIndex="5" dir="s" state="o"/>
    <connection from="rej31off_j31" to="j31_j21" fromLane="1" toLane="2" via=":j31_5_1" tl="j31" linkIndex="6" dir="s" state="o"/>
    <connection from="rej31off_j31" to="j31_j21" fromLane="1" toLane="3" via=":j31_5_2" tl="j31" linkIndex="7" dir="s" state="o"/>
    <connection from="rej31off_j31" to="j31_j30" fromLane="1" toLane="2" via=":j31_8_0" tl="j31" linkIndex="8" dir="L" state="o"/>
    <connection from="rej31off_j31" to="j31_rej31on" fromLane="1" toLane="1" via=":j31_9_0" tl="j31" linkIndex="9" dir="l" state="o"/>
    <connection from="rej31off_rej31on" to="rej31on_rej30off" fromLane="0" toLane="0" via=":rej31on_0_0" dir="s" state="M"/>
    <connection from="rej31off_rej31on" to="rej31on_rej30off" fromLane="1" toLane="1" via=":rej31on_0_1" dir="s" state="M"/>
    <connection from="rej31on_rej30off" to="rej30off_j30" fromLane="0" toLane="1" via=":rej30off_0_0" dir="r" state="M"/>
    <connection from="rej31on_rej30off" to="rej30off_rej30on" fromLane="0" toLane="0" via=":rej30off_1_0" dir="s" state="M"/>
    <connection from="rej31on_rej30off" to="rej30off_rej30on" fromLane="1" toLane="1" via=":rej30off_1_1" dir="s" state="M"/>
    <connection from="rej32off_j32" to="j32_j22" fromLane="1" toLane="1" via=":j32_0_0" tl="j32" linkIndex="0" dir="s" state="o"/>
    <connection from="rej32off_j32" to="j32_j22" fromLane="1" toLane="2" via=":j32_0_1" tl="j32" linkIndex="1" dir="s" state="o"/>
    <connection from="rej32off_j32" to="j32_j31" fromLane="1" toLane="2" via=":j32_2_0" tl="j32" linkIndex="2" dir="L" state="o"/>
    <connection from="rej32off_j32" to="j32_rej32on" fromLane="1" toLane="1" via=":j32_3_0" tl="j32" linkIndex="3" dir="l" state="o"/>
    <connection from="rej32off_rej32on" to="rej32on_rej31off" fromLane="0" toLane="0" via=":rej32on_0_0" dir="s" state="M"/>
    <connection from="rej32off_rej32on" to="rej32on_rej31off" fromLane="1" toLane="1" via=":rej32on_0_1" dir="s" state="M"/>
    <connection from="rej32on_rej31off" to="rej31off_j31" fromLane="0" toLane="1" via=":rej31off_0_0" dir="r" state="M"/>
    <connection from="rej32on_rej31off" to="rej31off_rej31on" fromLane="0" toLane="0" via=":rej31off_1_0" dir="s" state="M"/>
    <connection from="rej32on_rej31off" to="rej31off_rej31on" fromLane="1" toLane="1" via=":rej31off_1_1" dir="s" state="M"/>
    <connection from="rnj12off_j12" to="j12_j02" fromLane="1" toLane="1" via=":j12_11_0" tl="j12" linkIndex="11" dir="r" state="o"/>
    <connection from="rnj12off_j12" to="j12_j11" fromLane="1" toLane="1" via=":j12_12_0" tl="j12" linkIndex="12" dir="s" state="o"/>
    <connection from="rnj12off_j12" to="j12_j11" fromLane="1" toLane="2" via=":j12_12_1" tl="j12" linkIndex="13" dir="s" state="o"/>
    <connection from="rnj12off_j12" to="j12_j22" fromLane="1" toLane="2" via=":j12_14_0" tl="j12" linkIndex="14" dir="L" state="o"/>
    <connection from="rnj12off_j12" to="j12_rnj12on" fromLane="1" toLane="1" via=":j12_15_0" tl="j12" linkIndex="15" dir="l" state="o"/>
    <connection from="rnj12off_rnj12on" to="rnj12on_rnj22off" fromLane="0" toLane="0" via=":rnj12on_1_0" dir="s" state="M"/>
    <connection from="rnj12off_rnj12on" to="rnj12on_rnj22off" fromLane="1" toLane="1" via=":rnj12on_1_1" dir="s" state="M"/>
    <connection from="rnj12on_rnj22off" to="rnj22off_j22" fromLane="0" toLane="1" via=":rnj22off_0_0" dir="r" state="M"/>
    <connection from="rnj12on_rnj22off" to="rnj22off_rnj22on" fromLane="0" toLane="0" via=":rnj22off_1_0" dir="s" state="M"/>
    <connection from="rnj12on_rnj22off" to="rnj22off_rnj22on" fromLane="1" toLane="1" via=":rnj22off_1_1" dir="s" state="M"/>
    <connection from="rnj22off_j22" to="j22_j12" fromLane="1" toLane="1" via=":j22_11_0" tl="j22" linkIndex="11" dir="r" state="o"/>
    <connection from="rnj22off_j22" to="j22_j21" fromLane="1" toLane="1" via=":j22_12_0" tl="j22" linkIndex="12" dir="s" state="o"/>
    <connection from="rnj22off_j22" to="j22_j21" fromLane="1" toLane="2" via=":j22_12_1" tl="j22" linkIndex="13" dir="s" state="o"/>
    <connection from="rnj22off_j22" to="j22_j32" fromLane="1" toLane="2" via=":j22_14_0" tl="j22" linkIndex="14" dir="L" state="o"/>
    <connection from="rnj22off_j22" to="j22_rnj22on" fromLane="1" toLane="1" via=":j22_15_0" tl="j22" linkIndex="15" dir="l" state="o"/>
    <connection from="rnj22off_rnj22on" to="rnj22on_rc_ne" fromLane="0" toLane="0" via=":rnj22on_1_0" dir="s" state="M"/>
    <connection from="rnj22off_rnj22on" to="rnj22on_rc_ne" fromLane="1" toLane="1" via=":rnj22on_1_1" dir="s" state="M"/>
    <connection from="rnj22on_rc_ne" to="rc_ne_rej32off" fromLane="0" toLane="0" via=":rc_ne_0_0" dir="r" state="M"/>
    <connection from="rnj22on_rc_ne" to="rc_ne_rej32off" fromLane="1" toLane="1" via=":rc_ne_0_1" dir="r" state="M"/>
    <connection from="rsj10off_j10" to="j10_j20" fromLane="1" toLane="1" via=":j10_7_0" tl="j10" linkIndex="7" dir="r" state="o"/>
    <connection from="rsj10off_j10" to="j10_j11" fromLane="1" toLane="1" via=":j10_8_0" tl="j10" linkIndex="8" dir="s" state="o"/>
    <connection from="rsj10off_j10" to="j10_j11" fromLane="1" toLane="2" via=":j10_8_1" tl="j10" linkIndex="9" dir="s" state="o"/>
    <connection from="rsj10off_j10" to="j10_j00" fromLane="1" toLane="2" via=":j10_10_0" tl="j10" linkIndex="10" dir="L" state="o"/>
    <connection from="rsj10off_j10" to="j10_rsj10on" fromLane="1" toLane="1" via=":j10_11_0" tl="j10" linkIndex="11" dir="l" state="o"/>
    <connection from="rsj10off_rsj10on" to="rsj10on_rc_sw" fromLane="0" toLane="0" via=":rsj10on_1_0" dir="s" state="M"/>
    <connection from="rsj10off_rsj10on" to="rsj10on_rc_sw" fromLane="1" toLane="1" via=":rsj10on_1_1" dir="s" state="M"/>
    <connection from="rsj10on_rc_sw" to="rc_sw_rwj00off" fromLane="0" toLane="0" via=":rc_sw_0_0" dir="r" state="M"/>
    <connection from="rsj10on_rc_sw" to="rc_sw_rwj00off" fromLane="1" toLane="1" via=":rc_sw_0_1" dir="r" state="M"/>
    <connection from="rsj20off_j20" to="j20_j30" fromLane="1" toLane="1" via=":j20_7_0" tl="j20" linkIndex="7" dir="r" state="o"/>
    <connection from="rsj20off_j20" to="j20_j21" fromLane="1" toLane="1" via=":j20_8_0" tl="j20" linkIndex="8" dir="s" state="o"/>
    <connection from="rsj20off_j20" to="j20_j21" fromLane="1" toLane="2" via=":j20_8_1" tl="j20" linkIndex="9" dir="s" state="o"/>
    <connection from="rsj20off_j20" to="j20_j10" fromLane="1" toLane="2" via=":j20_10_0" tl="j20" linkIndex="10" dir="L" state="o"/>
    <connection from="rsj20off_j20" to="j20_rsj20on" fromLane="1" toLane="1" via=":j20_11_0" tl="j20" linkIndex="11" dir="l" state="o"/>
    <connection from="rsj20off_rsj20on" to="rsj20on_rsj10off" fromLane="0" toLane="0" via=":rsj20on_1_0" dir="s" state="M"/>
    <connection from="rsj20off_rsj20on" to="rsj20on_rsj10off" fromLane="1" toLane="1" via=":rsj20on_1_1" dir="s" state="M"/>
    <connection from="rsj20on_rsj10off" to="rsj10off_j10" fromLane="0" toLane="1" via=":rsj10off_0_0" dir="r" state="M"/>
    <connection from="rsj20on_rsj10off" to="rsj10off_rsj10on" fromLane="0" toLane="0" via=":rsj10off_1_0" dir="s" state="M"/>
    <connection from="rsj20on_rsj10off" to="rsj10off_rsj10on" fromLane="1" toLane="1" via=":rsj10off_1_1" dir="s" state="M"/>
    <connection from="rwj00off_j00" to="j00_j10" fromLane="1" toLane="1" via=":j00_4_0" tl="j00" linkIndex="4" dir="s" state="o"/>
    <connection from="rwj00off_j00" to="j00_j10" fromLane="1" toLane="2" via=":j00_4_1" tl="j00" linkIndex="5" dir="s" state="o"/>
    <connection from="rwj00off_j00" to="j00_j01" fromLane="1" toLane="2" via=":j00_6_0" tl="j00" linkIndex="6" dir="L" state="o"/>
    <connection from="rwj00off_j00" to="j00_rwj00on" fromLane="1" toLane="1" via=":j00_7_0" tl="j00" linkIndex="7" dir="l" state="o"/>
    <connection from="rwj00off_rwj00on" to="rwj00on_rwj01off" fromLane="0" toLane="0" via=":rwj00on_1_0" dir="s" state="M"/>
    <connection from="rwj00off_rwj00on" to="rwj00on_rwj01off" fromLane="1" toLane="1" via=":rwj00on_1_1" dir="s" state="M"/>
    <connection from="rwj00on_rwj01off" to="rwj01off_j01" fromLane="0" toLane="1" via=":rwj01off_0_0" dir="r" state="M"/>
    <connection from="rwj00on_rwj01off" to="rwj01off_rwj01on" fromLane="0" toLane="0" via=":rwj01off_1_0" dir="s" state="M"/>
    <connection from="rwj00on_rwj01off" to="rwj01off_rwj01on" fromLane="1" toLane="1" via=":rwj01off_1_1" dir="s" state="M"/>
    <connection from="rwj01off_j01" to="j01_j00" fromLane="1" toLane="1" via=":j01_11_0" tl="j01" linkIndex="11" dir="r" state="o"/>
    <connection from="rwj01off_j01" to="j01_j11" fromLane="1" toLane="1" via=":j01_12_0" tl="j01" linkIndex="12" dir="s" state="o"/>
    <connection from="rwj01off_j01" to="j01_j11" fromLane="1" toLane="2" via=":j01_12_1" tl="j01" linkIndex="13" dir="s" state="o"/>
    <connection from="rwj01off_j01" to="j01_j11" fromLane="1" toLane="3" via=":j01_12_2" tl="j01" linkIndex="14" dir="s" state="o"/>
    <connection from="rwj01off_j01" to="j01_j02" fromLane="1" toLane="2" via=":j01_15_0" tl="j01" linkIndex="15" dir="L" state="o"/>
    <connection from="rwj01off_j01" to="j01_rwj01on" fromLane="1" toLane="1" via=":j01_16_0" tl="j01" linkIndex="16" dir="l" state="o"/>
    <connection from="rwj01off_rwj01on" to="rwj01on_rwj02off" fromLane="0" toLane="0" via=":rwj01on_1_0" dir="s" state="M"/>
    <connection from="rwj01off_rwj01on" to="rwj01on_rwj02off" fromLane="1" toLane="1" via=":rwj01on_1_1" dir="s" state="M"/>
    <connection from="rwj01on_rwj02off" to="rwj02off_j02" fromLane="0" toLane="1" via=":rwj02off_0_0" dir="r" state="M"/>
    <connection from="rwj01on_rwj02off" to="rwj02off_rwj02on" fromLane="0" toLane="0" via=":rwj02off_1_0" dir="s" state="M"/>
    <connection from="rwj01on_rwj02off" to="rwj02off_rwj02on" fromLane="1" toLane="1" via=":rwj02off_1_1" dir="s" state="M"/>
    <connection from="rwj02off_j02" to="j02_j01" fromLane="1" toLane="1" via=":j02_4_0" tl="j02" linkIndex="4" dir="r" state="o"/>
    <connection from="rwj02off_j02" to="j02_j12" fromLane="1" toLane="1" via=":j02_5_0" tl="j02" linkIndex="5" dir="s" state="o"/>
    <connection from="rwj02off_j02" to="j02_j12" fromLane="1" toLane="2" via=":j02_5_1" tl="j02" linkIndex="6" dir="s" state="o"/>
    <connection from="rwj02off_j02" to="j02_rwj02on" fromLane="1" toLane="1" via=":j02_7_0" tl="j02" linkIndex="7" dir="l" state="o"/>
    <connection from="rwj02off_rwj02on" to="rwj02on_rc_nw" fromLane="0" toLane="0" via=":rwj02on_1_0" dir="s" state="M"/>
    <connection from="rwj02off_rwj02on" to="rwj02on_rc_nw" fromLane="1" toLane="1" via=":rwj02on_1_1" dir="s" state="M"/>
    <connection from="rwj02on_rc_nw" to="rc_nw_rnj12off" fromLane="0" toLane="0" via=":rc_nw_0_0" dir="r" state="M"/>
    <connection from="rwj02on_rc_nw" to="rc_nw_rnj12off" fromLane="1" toLane="1" via=":rc_nw_0_1" dir="r" state="M"/>

    <connection from=":j00_0" to="j00_rwj00on" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j00_1" to="j00_j10" fromLane="0" toLane="2" via=":j00_8_0" dir="l" state="m"/>
    <connection from=":j00_8" to="j00_j10" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j00_2" to="j00_j01" fromLane="0" toLane="1" via=":j00_9_0" dir="r" state="m"/>
    <connection from=":j00_9" to="j00_j01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j00_3" to="j00_rwj00on" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j00_4" to="j00_j10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j00_4" to="j00_j10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j00_6" to="j00_j01" fromLane="0" toLane="2" via=":j00_10_0" dir="L" state="m"/>
    <connection from=":j00_10" to="j00_j01" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":j00_7" to="j00_rwj00on" fromLane="0" toLane="1" via=":j00_11_0" dir="l" state="m"/>
    <connection from=":j00_11" to="j00_rwj00on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j01_0" to="j01_rwj01on" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j01_1" to="j01_j00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j01_1" to="j01_j00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j01_3" to="j01_j11" fromLane="0" toLane="3" via=":j01_17_0" dir="l" state="m"/>
    <connection from=":j01_17" to="j01_j11" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":j01_4" to="j01_j02" fromLane="0" toLane="1" via=":j01_18_0" dir="r" state="m"/>
    <connection from=":j01_18" to="j01_j02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j01_5" to="j01_rwj01on" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j01_6" to="j01_j00" fromLane="0" toLane="2" via=":j01_19_0" dir="l" state="m"/>
    <connection from=":j01_19" to="j01_j00" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j01_7" to="j01_j11" fromLane="0" toLane="1" via=":j01_20_0" dir="r" state="m"/>
    <connection from=":j01_20" to="j01_j11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j01_8" to="j01_j02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j01_8" to="j01_j02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j01_10" to="j01_rwj01on" fromLane="0" toLane="1" via=":j01_21_0" dir="l" state="m"/>
    <connection from=":j01_21" to="j01_rwj01on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j01_11" to="j01_j00" fromLane="0" toLane="1" via=":j01_22_0" dir="r" state="m"/>
    <connection from=":j01_22" to="j01_j00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j01_12" to="j01_j11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j01_12" to="j01_j11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j01_12" to="j01_j11" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":j01_15" to="j01_j02" fromLane="0" toLane="2" via=":j01_23_0" dir="L" state="m"/>
    <connection from=":j01_23" to="j01_j02" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":j01_16" to="j01_rwj01on" fromLane="0" toLane="1" via=":j01_24_0" dir="l" state="m"/>
    <connection from=":j01_24" to="j01_rwj01on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j02_0" to="j02_rwj02on" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j02_1" to="j02_j01" fromLane="0" toLane="2" via=":j02_8_0" dir="l" state="m"/>
    <connection from=":j02_8" to="j02_j01" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j02_2" to="j02_j12" fromLane="0" toLane="1" via=":j02_9_0" dir="r" state="m"/>
    <connection from=":j02_9" to="j02_j12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j02_3" to="j02_rwj02on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j02_4" to="j02_j01" fromLane="0" toLane="1" via=":j02_10_0" dir="r" state="m"/>
    <connection from=":j02_10" to="j02_j01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j02_5" to="j02_j12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j02_5" to="j02_j12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j02_7" to="j02_rwj02on" fromLane="0" toLane="1" via=":j02_11_0" dir="l" state="m"/>
    <connection from=":j02_11" to="j02_rwj02on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j10_0" to="j10_j00" fromLane="0" toLane="1" via=":j10_16_0" dir="r" state="m"/>
    <connection from=":j10_16" to="j10_j00" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j10_1" to="j10_rsj10on" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j10_2" to="j10_j20" fromLane="0" toLane="2" via=":j10_17_0" dir="l" state="m"/>
    <connection from=":j10_17" to="j10_j20" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j10_3" to="j10_j11" fromLane="0" toLane="1" via=":j10_18_0" dir="r" state="m"/>
    <connection from=":j10_18" to="j10_j11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j10_4" to="j10_j00" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j10_4" to="j10_j00" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j10_6" to="j10_rsj10on" fromLane="0" toLane="1" via=":j10_19_0" dir="l" state="m"/>
    <connection from=":j10_19" to="j10_rsj10on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j10_7" to="j10_j20" fromLane="0" toLane="1" via=":j10_20_0" dir="r" state="m"/>
    <connection from=":j10_20" to="j10_j20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j10_8" to="j10_j11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j10_8" to="j10_j11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j10_10" to="j10_j00" fromLane="0" toLane="2" via=":j10_21_0" dir="L" state="m"/>
    <connection from=":j10_21" to="j10_j00" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":j10_11" to="j10_rsj10on" fromLane="0" toLane="1" via=":j10_22_0" dir="l" state="m"/>
    <connection from=":j10_22" to="j10_rsj10on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j10_12" to="j10_rsj10on" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j10_13" to="j10_j20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j10_13" to="j10_j20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j10_15" to="j10_j11" fromLane="0" toLane="2" via=":j10_23_0" dir="l" state="m"/>
    <connection from=":j10_23" to="j10_j11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j11_0" to="j11_j01" fromLane="0" toLane="1" via=":j11_18_0" dir="r" state="m"/>
    <connection from=":j11_18" to="j11_j01" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j11_1" to="j11_j10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j11_1" to="j11_j10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j11_3" to="j11_j21" fromLane="0" toLane="3" via=":j11_19_0" dir="l" state="m"/>
    <connection from=":j11_19" to="j11_j21" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":j11_4" to="j11_j12" fromLane="0" toLane="1" via=":j11_20_0" dir="r" state="m"/>
    <connection from=":j11_20" to="j11_j12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j11_5" to="j11_j01" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j11_5" to="j11_j01" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j11_5" to="j11_j01" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":j11_8" to="j11_j10" fromLane="0" toLane="2" via=":j11_21_0" dir="l" state="m"/>
    <connection from=":j11_21" to="j11_j10" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j11_9" to="j11_j21" fromLane="0" toLane="1" via=":j11_22_0" dir="r" state="m"/>
    <connection from=":j11_22" to="j11_j21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j11_10" to="j11_j12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j11_10" to="j11_j12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j11_12" to="j11_j01" fromLane="0" toLane="3" via=":j11_23_0" dir="l" state="m"/>
    <connection from=":j11_23" to="j11_j01" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":j11_13" to="j11_j10" fromLane="0" toLane="1" via=":j11_24_0" dir="r" state="m"/>
    <connection from=":j11_24" to="j11_j10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j11_14" to="j11_j21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j11_14" to="j11_j21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j11_14" to="j11_j21" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":j11_17" to="j11_j12" fromLane="0" toLane="2" via=":j11_25_0" dir="l" state="m"/>
    <connection from=":j11_25" to="j11_j12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j12_0" to="j12_rnj12on" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j12_1" to="j12_j02" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j12_1" to="j12_j02" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j12_3" to="j12_j11" fromLane="0" toLane="2" via=":j12_16_0" dir="l" state="m"/>
    <connection from=":j12_16" to="j12_j11" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j12_4" to="j12_j22" fromLane="0" toLane="1" via=":j12_17_0" dir="r" state="m"/>
    <connection from=":j12_17" to="j12_j22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j12_5" to="j12_rnj12on" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j12_6" to="j12_j02" fromLane="0" toLane="2" via=":j12_18_0" dir="l" state="m"/>
    <connection from=":j12_18" to="j12_j02" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j12_7" to="j12_j11" fromLane="0" toLane="1" via=":j12_19_0" dir="r" state="m"/>
    <connection from=":j12_19" to="j12_j11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j12_8" to="j12_j22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j12_8" to="j12_j22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j12_10" to="j12_rnj12on" fromLane="0" toLane="1" via=":j12_20_0" dir="l" state="m"/>
    <connection from=":j12_20" to="j12_rnj12on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j12_11" to="j12_j02" fromLane="0" toLane="1" via=":j12_21_0" dir="r" state="m"/>
    <connection from=":j12_21" to="j12_j02" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j12_12" to="j12_j11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j12_12" to="j12_j11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j12_14" to="j12_j22" fromLane="0" toLane="2" via=":j12_22_0" dir="L" state="m"/>
    <connection from=":j12_22" to="j12_j22" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":j12_15" to="j12_rnj12on" fromLane="0" toLane="1" via=":j12_23_0" dir="l" state="m"/>
    <connection from=":j12_23" to="j12_rnj12on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j20_0" to="j20_j10" fromLane="0" toLane="1" via=":j20_16_0" dir="r" state="m"/>
    <connection from=":j20_16" to="j20_j10" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j20_1" to="j20_rsj20on" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_2" to="j20_j30" fromLane="0" toLane="2" via=":j20_17_0" dir="l" state="m"/>
    <connection from=":j20_17" to="j20_j30" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j20_3" to="j20_j21" fromLane="0" toLane="1" via=":j20_18_0" dir="r" state="m"/>
    <connection from=":j20_18" to="j20_j21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j20_4" to="j20_j10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_4" to="j20_j10" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j20_6" to="j20_rsj20on" fromLane="0" toLane="1" via=":j20_19_0" dir="l" state="m"/>
    <connection from=":j20_19" to="j20_rsj20on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j20_7" to="j20_j30" fromLane="0" toLane="1" via=":j20_20_0" dir="r" state="m"/>
    <connection from=":j20_20" to="j20_j30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j20_8" to="j20_j21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_8" to="j20_j21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j20_10" to="j20_j10" fromLane="0" toLane="2" via=":j20_21_0" dir="L" state="m"/>
    <connection from=":j20_21" to="j20_j10" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":j20_11" to="j20_rsj20on" fromLane="0" toLane="1" via=":j20_22_0" dir="l" state="m"/>
    <connection from=":j20_22" to="j20_rsj20on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j20_12" to="j20_rsj20on" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j20_13" to="j20_j30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j20_13" to="j20_j30" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j20_15" to="j20_j21" fromLane="0" toLane="2" via=":j20_23_0" dir="l" state="m"/>
    <connection from=":j20_23" to="j20_j21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j21_0" to="j21_j11" fromLane="0" toLane="1" via=":j21_18_0" dir="r" state="m"/>
    <connection from=":j21_18" to="j21_j11" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j21_1" to="j21_j20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_1" to="j21_j20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j21_3" to="j21_j31" fromLane="0" toLane="3" via=":j21_19_0" dir="l" state="m"/>
    <connection from=":j21_19" to="j21_j31" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":j21_4" to="j21_j22" fromLane="0" toLane="1" via=":j21_20_0" dir="r" state="m"/>
    <connection from=":j21_20" to="j21_j22" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j21_5" to="j21_j11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_5" to="j21_j11" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j21_5" to="j21_j11" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":j21_8" to="j21_j20" fromLane="0" toLane="2" via=":j21_21_0" dir="l" state="m"/>
    <connection from=":j21_21" to="j21_j20" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j21_9" to="j21_j31" fromLane="0" toLane="1" via=":j21_22_0" dir="r" state="m"/>
    <connection from=":j21_22" to="j21_j31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j21_10" to="j21_j22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_10" to="j21_j22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j21_12" to="j21_j11" fromLane="0" toLane="3" via=":j21_23_0" dir="l" state="m"/>
    <connection from=":j21_23" to="j21_j11" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":j21_13" to="j21_j20" fromLane="0" toLane="1" via=":j21_24_0" dir="r" state="m"/>
    <connection from=":j21_24" to="j21_j20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j21_14" to="j21_j31" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j21_14" to="j21_j31" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j21_14" to="j21_j31" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":j21_17" to="j21_j22" fromLane="0" toLane="2" via=":j21_25_0" dir="l" state="m"/>
    <connection from=":j21_25" to="j21_j22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j22_0" to="j22_rnj22on" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j22_1" to="j22_j12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j22_1" to="j22_j12" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j22_3" to="j22_j21" fromLane="0" toLane="2" via=":j22_16_0" dir="l" state="m"/>
    <connection from=":j22_16" to="j22_j21" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j22_4" to="j22_j32" fromLane="0" toLane="1" via=":j22_17_0" dir="r" state="m"/>
    <connection from=":j22_17" to="j22_j32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j22_5" to="j22_rnj22on" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j22_6" to="j22_j12" fromLane="0" toLane="2" via=":j22_18_0" dir="l" state="m"/>
    <connection from=":j22_18" to="j22_j12" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j22_7" to="j22_j21" fromLane="0" toLane="1" via=":j22_19_0" dir="r" state="m"/>
    <connection from=":j22_19" to="j22_j21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j22_8" to="j22_j32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j22_8" to="j22_j32" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j22_10" to="j22_rnj22on" fromLane="0" toLane="1" via=":j22_20_0" dir="l" state="m"/>
    <connection from=":j22_20" to="j22_rnj22on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j22_11" to="j22_j12" fromLane="0" toLane="1" via=":j22_21_0" dir="r" state="m"/>
    <connection from=":j22_21" to="j22_j12" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j22_12" to="j22_j21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j22_12" to="j22_j21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j22_14" to="j22_j32" fromLane="0" toLane="2" via=":j22_22_0" dir="L" state="m"/>
    <connection from=":j22_22" to="j22_j32" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":j22_15" to="j22_rnj22on" fromLane="0" toLane="1" via=":j22_23_0" dir="l" state="m"/>
    <connection from=":j22_23" to="j22_rnj22on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j30_0" to="j30_j20" fromLane="0" toLane="1" via=":j30_8_0" dir="r" state="m"/>
    <connection from=":j30_8" to="j30_j20" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j30_1" to="j30_rej30on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j30_2" to="j30_j31" fromLane="0" toLane="1" via=":j30_9_0" dir="r" state="m"/>
    <connection from=":j30_9" to="j30_j31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j30_3" to="j30_j20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j30_3" to="j30_j20" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j30_5" to="j30_rej30on" fromLane="0" toLane="1" via=":j30_10_0" dir="l" state="m"/>
    <connection from=":j30_10" to="j30_rej30on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j30_6" to="j30_rej30on" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j30_7" to="j30_j31" fromLane="0" toLane="2" via=":j30_11_0" dir="l" state="m"/>
    <connection from=":j30_11" to="j30_j31" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j31_0" to="j31_j21" fromLane="0" toLane="1" via=":j31_17_0" dir="r" state="m"/>
    <connection from=":j31_17" to="j31_j21" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j31_1" to="j31_j30" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j31_1" to="j31_j30" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j31_3" to="j31_rej31on" fromLane="0" toLane="1" via=":j31_18_0" dir="l" state="m"/>
    <connection from=":j31_18" to="j31_rej31on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j31_4" to="j31_j32" fromLane="0" toLane="1" via=":j31_19_0" dir="r" state="m"/>
    <connection from=":j31_19" to="j31_j32" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j31_5" to="j31_j21" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j31_5" to="j31_j21" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j31_5" to="j31_j21" fromLane="2" toLane="3" dir="s" state="M"/>
    <connection from=":j31_8" to="j31_j30" fromLane="0" toLane="2" via=":j31_20_0" dir="L" state="m"/>
    <connection from=":j31_20" to="j31_j30" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":j31_9" to="j31_rej31on" fromLane="0" toLane="1" via=":j31_21_0" dir="l" state="m"/>
    <connection from=":j31_21" to="j31_rej31on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j31_10" to="j31_rej31on" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j31_11" to="j31_j32" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j31_11" to="j31_j32" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j31_13" to="j31_j21" fromLane="0" toLane="3" via=":j31_22_0" dir="l" state="m"/>
    <connection from=":j31_22" to="j31_j21" fromLane="0" toLane="3" dir="l" state="m"/>
    <connection from=":j31_14" to="j31_j30" fromLane="0" toLane="1" via=":j31_23_0" dir="r" state="m"/>
    <connection from=":j31_23" to="j31_j30" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j31_15" to="j31_rej31on" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j31_16" to="j31_j32" fromLane="0" toLane="2" via=":j31_24_0" dir="l" state="m"/>
    <connection from=":j31_24" to="j31_j32" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j32_0" to="j32_j22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":j32_0" to="j32_j22" fromLane="1" toLane="2" dir="s" state="M"/>
    <connection from=":j32_2" to="j32_j31" fromLane="0" toLane="2" via=":j32_8_0" dir="L" state="m"/>
    <connection from=":j32_8" to="j32_j31" fromLane="0" toLane="2" dir="L" state="m"/>
    <connection from=":j32_3" to="j32_rej32on" fromLane="0" toLane="1" via=":j32_9_0" dir="l" state="m"/>
    <connection from=":j32_9" to="j32_rej32on" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":j32_4" to="j32_rej32on" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":j32_5" to="j32_j22" fromLane="0" toLane="2" via=":j32_10_0" dir="l" state="m"/>
    <connection from=":j32_10" to="j32_j22" fromLane="0" toLane="2" dir="l" state="m"/>
    <connection from=":j32_6" to="j32_j31" fromLane="0" toLane="1" via=":j32_11_0" dir="r" state="m"/>
    <connection from=":j32_11" to="j32_j31" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":j32_7" to="j32_rej32on" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":rc_ne_0" to="rc_ne_rej32off" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rc_ne_0" to="rc_ne_rej32off" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rc_nw_0" to="rc_nw_rnj12off" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rc_nw_0" to="rc_nw_rnj12off" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rc_se_0" to="rc_se_rsj20off" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rc_se_0" to="rc_se_rsj20off" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rc_sw_0" to="rc_sw_rwj00off" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rc_sw_0" to="rc_sw_rwj00off" fromLane="1" toLane="1" dir="r" state="M"/>
    <connection from=":rej30off_0" to="rej30off_j30" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rej30off_1" to="rej30off_rej30on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rej30off_1" to="rej30off_rej30on" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rej30on_0" to="rej30on_rc_se" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rej30on_0" to="rej30on_rc_se" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rej30on_2" to="rej30on_rc_se" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rej31off_0" to="rej31off_j31" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rej31off_1" to="rej31off_rej31on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rej31off_1" to="rej31off_rej31on" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rej31on_0" to="rej31on_rej30off" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rej31on_0" to="rej31on_rej30off" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rej31on_2" to="rej31on_rej30off" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rej32off_0" to="rej32off_j32" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rej32off_1" to="rej32off_rej32on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rej32off_1" to="rej32off_rej32on" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rej32on_0" to="rej32on_rej31off" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rej32on_0" to="rej32on_rej31off" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rej32on_2" to="rej32on_rej31off" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rnj12off_0" to="rnj12off_j12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rnj12off_1" to="rnj12off_rnj12on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rnj12off_1" to="rnj12off_rnj12on" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rnj12on_0" to="rnj12on_rnj22off" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rnj12on_1" to="rnj12on_rnj22off" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rnj12on_1" to="rnj12on_rnj22off" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rnj22off_0" to="rnj22off_j22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rnj22off_1" to="rnj22off_rnj22on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rnj22off_1" to="rnj22off_rnj22on" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rnj22on_0" to="rnj22on_rc_ne" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rnj22on_1" to="rnj22on_rc_ne" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rnj22on_1" to="rnj22on_rc_ne" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rsj10off_0" to="rsj10off_j10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rsj10off_1" to="rsj10off_rsj10on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rsj10off_1" to="rsj10off_rsj10on" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rsj10on_0" to="rsj10on_rc_sw" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rsj10on_1" to="rsj10on_rc_sw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rsj10on_1" to="rsj10on_rc_sw" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rsj20off_0" to="rsj20off_j20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rsj20off_1" to="rsj20off_rsj20on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rsj20off_1" to="rsj20off_rsj20on" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rsj20on_0" to="rsj20on_rsj10off" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rsj20on_1" to="rsj20on_rsj10off" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rsj20on_1" to="rsj20on_rsj10off" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rwj00off_0" to="rwj00off_j00" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rwj00off_1" to="rwj00off_rwj00on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rwj00off_1" to="rwj00off_rwj00on" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rwj00on_0" to="rwj00on_rwj01off" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rwj00on_1" to="rwj00on_rwj01off" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rwj00on_1" to="rwj00on_rwj01off" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rwj01off_0" to="rwj01off_j01" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rwj01off_1" to="rwj01off_rwj01on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rwj01off_1" to="rwj01off_rwj01on" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rwj01on_0" to="rwj01on_rwj02off" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rwj01on_1" to="rwj01on_rwj02off" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rwj01on_1" to="rwj01on_rwj02off" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rwj02off_0" to="rwj02off_j02" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":rwj02off_1" to="rwj02off_rwj02on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rwj02off_1" to="rwj02off_rwj02on" fromLane="1" toLane="1" dir="s" state="M"/>
    <connection from=":rwj02on_0" to="rwj02on_rc_nw" fromLane="0" toLane="0" dir="r" state="M"/>
    <connection from=":rwj02on_1" to="rwj02on_rc_nw" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":rwj02on_1" to="rwj02on_rc_nw" fromLane="1" toLane="1" dir="s" state="M"/>

    <connection from=":j00_c0" to=":j00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j00_c1" to=":j00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j00_w0" to="j00_rwj00on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j01_j00" to=":j00_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j00_w1" to=":j00_c0" fromLane="0" toLane="0" tl="j00" linkIndex="8" dir="s" state="M"/>
    <connection from=":j00_w1" to="j00_j01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j10_j00" to=":j00_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j00_w2" to=":j00_c1" fromLane="0" toLane="0" tl="j00" linkIndex="9" dir="s" state="M"/>
    <connection from=":j00_w2" to="j00_j10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rwj00off_j00" to=":j00_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_c0" to=":j01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_c1" to=":j01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_c2" to=":j01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_w0" to="j01_rwj01on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j02_j01" to=":j01_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_w1" to=":j01_c0" fromLane="0" toLane="0" tl="j01" linkIndex="17" dir="s" state="M"/>
    <connection from=":j01_w1" to="j01_j02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j11_j01" to=":j01_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_w2" to=":j01_c1" fromLane="0" toLane="0" tl="j01" linkIndex="18" dir="s" state="M"/>
    <connection from=":j01_w2" to="j01_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j00_j01" to=":j01_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j01_w3" to=":j01_c2" fromLane="0" toLane="0" tl="j01" linkIndex="19" dir="s" state="M"/>
    <connection from=":j01_w3" to="j01_j00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rwj01off_j01" to=":j01_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_c0" to=":j02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_c1" to=":j02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_w0" to="j02_rwj02on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j12_j02" to=":j02_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_w1" to=":j02_c0" fromLane="0" toLane="0" tl="j02" linkIndex="8" dir="s" state="M"/>
    <connection from=":j02_w1" to="j02_j12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j01_j02" to=":j02_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j02_w2" to=":j02_c1" fromLane="0" toLane="0" tl="j02" linkIndex="9" dir="s" state="M"/>
    <connection from=":j02_w2" to="j02_j01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rwj02off_j02" to=":j02_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_c0" to=":j10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_c1" to=":j10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_c2" to=":j10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_w0" to=":j10_c2" fromLane="0" toLane="0" tl="j10" linkIndex="18" dir="s" state="M"/>
    <connection from=":j10_w0" to="j10_j00" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j11_j10" to=":j10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_w1" to=":j10_c0" fromLane="0" toLane="0" tl="j10" linkIndex="16" dir="s" state="M"/>
    <connection from=":j10_w1" to="j10_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j20_j10" to=":j10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_w2" to=":j10_c1" fromLane="0" toLane="0" tl="j10" linkIndex="17" dir="s" state="M"/>
    <connection from=":j10_w2" to="j10_j20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rsj10off_j10" to=":j10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j10_w3" to="j10_rsj10on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j00_j10" to=":j10_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_c0" to=":j11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_c1" to=":j11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_c2" to=":j11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_c3" to=":j11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_w0" to=":j11_c3" fromLane="0" toLane="0" tl="j11" linkIndex="21" dir="s" state="M"/>
    <connection from=":j11_w0" to="j11_j01" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j12_j11" to=":j11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_w1" to=":j11_c0" fromLane="0" toLane="0" tl="j11" linkIndex="18" dir="s" state="M"/>
    <connection from=":j11_w1" to="j11_j12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j21_j11" to=":j11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_w2" to=":j11_c1" fromLane="0" toLane="0" tl="j11" linkIndex="19" dir="s" state="M"/>
    <connection from=":j11_w2" to="j11_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j10_j11" to=":j11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j11_w3" to=":j11_c2" fromLane="0" toLane="0" tl="j11" linkIndex="20" dir="s" state="M"/>
    <connection from=":j11_w3" to="j11_j10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j01_j11" to=":j11_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_c0" to=":j12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_c1" to=":j12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_c2" to=":j12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_w0" to="j12_rnj12on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j22_j12" to=":j12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_w1" to=":j12_c0" fromLane="0" toLane="0" tl="j12" linkIndex="16" dir="s" state="M"/>
    <connection from=":j12_w1" to="j12_j22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j11_j12" to=":j12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_w2" to=":j12_c1" fromLane="0" toLane="0" tl="j12" linkIndex="17" dir="s" state="M"/>
    <connection from=":j12_w2" to="j12_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j02_j12" to=":j12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j12_w3" to=":j12_c2" fromLane="0" toLane="0" tl="j12" linkIndex="18" dir="s" state="M"/>
    <connection from=":j12_w3" to="j12_j02" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rnj12off_j12" to=":j12_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_c0" to=":j20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_c1" to=":j20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_c2" to=":j20_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_w0" to=":j20_c2" fromLane="0" toLane="0" tl="j20" linkIndex="18" dir="s" state="M"/>
    <connection from=":j20_w0" to="j20_j10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j21_j20" to=":j20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_w1" to=":j20_c0" fromLane="0" toLane="0" tl="j20" linkIndex="16" dir="s" state="M"/>
    <connection from=":j20_w1" to="j20_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j30_j20" to=":j20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_w2" to=":j20_c1" fromLane="0" toLane="0" tl="j20" linkIndex="17" dir="s" state="M"/>
    <connection from=":j20_w2" to="j20_j30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rsj20off_j20" to=":j20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j20_w3" to="j20_rsj20on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j10_j20" to=":j20_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_c0" to=":j21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_c1" to=":j21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_c2" to=":j21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_c3" to=":j21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_w0" to=":j21_c3" fromLane="0" toLane="0" tl="j21" linkIndex="21" dir="s" state="M"/>
    <connection from=":j21_w0" to="j21_j11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j22_j21" to=":j21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_w1" to=":j21_c0" fromLane="0" toLane="0" tl="j21" linkIndex="18" dir="s" state="M"/>
    <connection from=":j21_w1" to="j21_j22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j31_j21" to=":j21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_w2" to=":j21_c1" fromLane="0" toLane="0" tl="j21" linkIndex="19" dir="s" state="M"/>
    <connection from=":j21_w2" to="j21_j31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j20_j21" to=":j21_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j21_w3" to=":j21_c2" fromLane="0" toLane="0" tl="j21" linkIndex="20" dir="s" state="M"/>
    <connection from=":j21_w3" to="j21_j20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j11_j21" to=":j21_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_c0" to=":j22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_c1" to=":j22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_c2" to=":j22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_w0" to="j22_rnj22on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j32_j22" to=":j22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_w1" to=":j22_c0" fromLane="0" toLane="0" tl="j22" linkIndex="16" dir="s" state="M"/>
    <connection from=":j22_w1" to="j22_j32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j21_j22" to=":j22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_w2" to=":j22_c1" fromLane="0" toLane="0" tl="j22" linkIndex="17" dir="s" state="M"/>
    <connection from=":j22_w2" to="j22_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j12_j22" to=":j22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j22_w3" to=":j22_c2" fromLane="0" toLane="0" tl="j22" linkIndex="18" dir="s" state="M"/>
    <connection from=":j22_w3" to="j22_j12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rnj22off_j22" to=":j22_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_c0" to=":j30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_c1" to=":j30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_w0" to=":j30_c1" fromLane="0" toLane="0" tl="j30" linkIndex="9" dir="s" state="M"/>
    <connection from=":j30_w0" to="j30_j20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j31_j30" to=":j30_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_w1" to=":j30_c0" fromLane="0" toLane="0" tl="j30" linkIndex="8" dir="s" state="M"/>
    <connection from=":j30_w1" to="j30_j31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rej30off_j30" to=":j30_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j30_w2" to="j30_rej30on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j20_j30" to=":j30_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_c0" to=":j31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_c1" to=":j31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_c2" to=":j31_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_w0" to=":j31_c2" fromLane="0" toLane="0" tl="j31" linkIndex="19" dir="s" state="M"/>
    <connection from=":j31_w0" to="j31_j21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j32_j31" to=":j31_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_w1" to=":j31_c0" fromLane="0" toLane="0" tl="j31" linkIndex="17" dir="s" state="M"/>
    <connection from=":j31_w1" to="j31_j32" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rej31off_j31" to=":j31_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_w2" to="j31_rej31on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j30_j31" to=":j31_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j31_w3" to=":j31_c1" fromLane="0" toLane="0" tl="j31" linkIndex="18" dir="s" state="M"/>
    <connection from=":j31_w3" to="j31_j30" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j21_j31" to=":j31_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_c0" to=":j32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_c1" to=":j32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_w0" to=":j32_c1" fromLane="0" toLane="0" tl="j32" linkIndex="9" dir="s" state="M"/>
    <connection from=":j32_w0" to="j32_j22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="rej32off_j32" to=":j32_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_w1" to="j32_rej32on" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j31_j32" to=":j32_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":j32_w2" to=":j32_c0" fromLane="0" toLane="0" tl="j32" linkIndex="8" dir="s" state="M"/>
    <connection from=":j32_w2" to="j32_j31" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="j22_j32" to=":j32_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
