<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T02:19:50.585612+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="tests/data/mini/mini.nod.xml"/>
        <edge-files value="tests/data/mini/mini.edg.xml"/>
    </input>

    <output>
        <output-file value="mini.net.xml"/>
    </output>

    <processing>
        <offset.disable-normalization value="true"/>
    </processing>

    <pedestrian>
        <crossings.guess value="true"/>
        <walkingareas value="true"/>
    </pedestrian>

    <report>
        <no-warnings value="true"/>
    </report>

</netconvertConfiguration>
-->

<net version="1.20" junctionCornerDetail="5" walkingareas="true" limitTurnSpeed="5.50" xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/net_file.xsd">

    <location netOffset="0.00,0.00" convBoundary="50.00,50.00,230.00,150.00" origBoundary="50.00,50.00,230.00,150.00" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="8.00" length="26.05" shape="48.40,64.55 49.41,57.49 52.44,52.44 57.49,49.41 64.55,48.40"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="8.00" length="22.81" shape="48.40,64.55 49.21,57.31 51.66,54.00 55.73,54.61 61.42,59.16"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="48.40,64.55 49.20,63.35 50.00,62.95 50.80,63.35 51.60,64.55"/>
    </edge>
    <edge id=":1_3" function="internal">
        <lane id=":1_3_0" index="0" disallow="pedestrian" speed="6.26" length="13.24" shape="59.16,61.42 55.85,58.78 53.49,58.43 52.07,60.35 51.60,64.55"/>
    </edge>
    <edge id=":1_4" function="internal">
        <lane id=":1_4_0" index="0" disallow="pedestrian" speed="8.00" length="22.81" shape="59.16,61.42 54.61,55.73 54.00,51.66 57.31,49.21 64.55,48.40"/>
    </edge>
    <edge id=":1_5" function="internal">
        <lane id=":1_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="59.16,61.42 58.88,60.01 59.16,59.16 60.01,58.88 61.42,59.16"/>
    </edge>
    <edge id=":1_6" function="internal">
        <lane id=":1_6_0" index="0" disallow="pedestrian" speed="6.26" length="13.24" shape="64.55,51.60 60.35,52.07 58.43,53.49 58.78,55.85 61.42,59.16"/>
    </edge>
    <edge id=":1_7" function="internal">
        <lane id=":1_7_0" index="0" disallow="pedestrian" speed="8.00" length="20.89" shape="64.55,51.60 58.89,52.41 54.84,54.84 52.41,58.89 51.60,64.55"/>
    </edge>
    <edge id=":1_8" function="internal">
        <lane id=":1_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="64.55,51.60 63.35,50.80 62.95,50.00 63.35,49.20 64.55,48.40"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="1to4 4to1">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="53.20,62.55 46.80,62.55" outlineShape="53.20,64.55 46.80,64.55 45.16,60.55 44.80,64.55 46.80,64.55 46.80,60.55 53.20,60.55 55.20,60.63 54.41,60.64 53.74,61.30 53.33,62.60"/>
    </edge>
    <edge id=":1_c1" function="crossing" crossingEdges="1to3 3to1">
        <lane id=":1_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="61.14,56.61 56.61,61.14" outlineShape="62.62,57.96 57.96,62.62 56.55,61.27 55.35,60.63 54.41,60.64 53.84,61.20 55.20,59.73 59.73,55.20 61.20,53.84 60.64,54.41 60.63,55.35 61.27,56.55"/>
    </edge>
    <edge id=":1_c2" function="crossing" crossingEdges="1to2 2to1">
        <lane id=":1_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="62.55,46.80 62.55,53.20" outlineShape="64.55,46.80 64.55,53.20 62.60,53.33 61.30,53.74 60.64,54.41 60.63,55.20 60.55,53.20 60.55,46.80 60.55,45.16 58.52,45.35 53.58,46.99 49.74,49.74 46.99,53.58 45.35,58.52 44.80,64.55 46.80,64.55 47.29,59.13 48.77,54.69 51.24,51.24 54.69,48.77 59.13,47.29"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.02" width="4.00" shape="64.55,46.80 64.55,44.80 58.52,45.35 53.58,46.99 49.74,49.74 46.99,53.58 45.35,58.52 44.80,64.55 46.80,64.55 47.29,59.13 48.77,54.69 51.24,51.24 54.69,48.77 59.13,47.29"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="53.20,64.55 55.20,64.55 56.61,63.97 58.03,62.55 56.55,61.27 55.35,60.63 54.41,60.64 53.74,61.30 53.33,62.60"/>
    </edge>
    <edge id=":1_w2" function="walkingarea">
        <lane id=":1_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="62.55,58.03 63.97,56.61 64.55,55.20 64.55,53.20 62.60,53.33 61.30,53.74 60.64,54.41 60.63,55.35 61.27,56.55"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="148.40,57.20 148.05,54.75 147.00,53.00 145.25,51.95 142.80,51.60"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="142.80,48.40 146.65,48.95 149.40,50.60 151.05,53.35 151.60,57.20"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="2to3 3to2">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="153.20,55.20 146.80,55.20" outlineShape="153.30,57.20 146.70,57.20 142.80,53.20 142.80,55.20 144.80,57.20 146.80,57.20 142.80,53.20 152.64,53.20 152.91,54.02"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.53" width="4.00" shape="142.80,53.20 142.80,55.20 144.80,57.20 146.80,57.20 146.69,55.98 146.36,54.98 145.80,54.20 145.02,53.64 144.02,53.31"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="10.52" width="4.00" shape="153.20,57.20 155.20,57.20 156.70,50.00 156.70,47.00 142.80,44.80 142.80,46.80 145.98,47.09 148.58,47.96 150.60,49.40 152.04,51.42 152.91,54.02"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" disallow="pedestrian" speed="8.00" length="26.05" shape="151.60,135.45 150.59,142.51 147.56,147.56 142.51,150.59 135.45,151.60"/>
    </edge>
    <edge id=":3_1" function="internal">
        <lane id=":3_1_0" index="0" disallow="pedestrian" speed="8.00" length="22.81" shape="151.60,135.45 150.79,142.69 148.34,146.00 144.27,145.39 138.58,140.84"/>
    </edge>
    <edge id=":3_2" function="internal">
        <lane id=":3_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="151.60,135.45 150.80,136.65 150.00,137.05 149.20,136.65 148.40,135.45"/>
    </edge>
    <edge id=":3_3" function="internal">
        <lane id=":3_3_0" index="0" disallow="pedestrian" speed="6.26" length="13.24" shape="140.84,138.58 144.15,141.22 146.51,141.57 147.93,139.65 148.40,135.45"/>
    </edge>
    <edge id=":3_4" function="internal">
        <lane id=":3_4_0" index="0" disallow="pedestrian" speed="8.00" length="22.81" shape="140.84,138.58 145.39,144.27 146.00,148.34 142.69,150.79 135.45,151.60"/>
    </edge>
    <edge id=":3_5" function="internal">
        <lane id=":3_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="140.84,138.58 141.12,139.99 140.84,140.84 139.99,141.12 138.58,140.84"/>
    </edge>
    <edge id=":3_6" function="internal">
        <lane id=":3_6_0" index="0" disallow="pedestrian" speed="6.26" length="13.24" shape="135.45,148.40 139.65,147.93 141.57,146.51 141.22,144.15 138.58,140.84"/>
    </edge>
    <edge id=":3_7" function="internal">
        <lane id=":3_7_0" index="0" disallow="pedestrian" speed="8.00" length="20.89" shape="135.45,148.40 141.11,147.59 145.16,145.16 147.59,141.11 148.40,135.45"/>
    </edge>
    <edge id=":3_8" function="internal">
        <lane id=":3_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="135.45,148.40 136.65,149.20 137.05,150.00 136.65,150.80 135.45,151.60"/>
    </edge>
    <edge id=":3_c0" function="crossing" crossingEdges="3to2 2to3">
        <lane id=":3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="146.80,137.45 153.20,137.45" outlineShape="146.70,135.45 153.30,135.45 154.84,139.45 155.20,135.45 153.20,135.45 153.20,139.45 146.80,139.45 144.80,139.37 145.59,139.36 146.26,138.70 146.67,137.40"/>
    </edge>
    <edge id=":3_c1" function="crossing" crossingEdges="3to1 1to3">
        <lane id=":3_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="138.86,143.39 143.39,138.86" outlineShape="137.38,142.04 142.04,137.38 143.45,138.73 144.65,139.37 145.59,139.36 146.16,138.80 144.80,140.27 140.27,144.80 138.80,146.16 139.36,145.59 139.37,144.65 138.73,143.45"/>
    </edge>
    <edge id=":3_c2" function="crossing" crossingEdges="3to4 4to3">
        <lane id=":3_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="137.45,153.20 137.45,146.80" outlineShape="135.45,153.30 135.45,146.70 137.40,146.67 138.70,146.26 139.36,145.59 139.37,144.80 139.45,146.80 139.45,153.20 139.45,154.84 141.48,154.65 146.42,153.01 150.26,150.26 153.01,146.42 154.65,141.48 155.20,135.45 153.20,135.45 152.71,140.87 151.23,145.31 148.76,148.76 145.31,151.23 140.87,152.71"/>
    </edge>
    <edge id=":3_w0" function="walkingarea">
        <lane id=":3_w0_0" index="0" allow="pedestrian" speed="2.78" length="17.02" width="4.00" shape="135.45,153.20 135.45,155.20 141.48,154.65 146.42,153.01 150.26,150.26 153.01,146.42 154.65,141.48 155.20,135.45 153.20,135.45 152.71,140.87 151.23,145.31 148.76,148.76 145.31,151.23 140.87,152.71"/>
    </edge>
    <edge id=":3_w1" function="walkingarea">
        <lane id=":3_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="146.80,135.45 144.80,135.45 143.39,136.03 141.97,137.45 143.45,138.73 144.65,139.37 145.59,139.36 146.26,138.70 146.67,137.40"/>
    </edge>
    <edge id=":3_w2" function="walkingarea">
        <lane id=":3_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="137.45,141.97 136.03,143.39 135.45,144.80 135.45,146.80 137.40,146.67 138.70,146.26 139.36,145.59 139.37,144.65 138.73,143.45"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="pedestrian" speed="7.10" length="10.97" shape="55.20,151.60 52.22,151.18 50.10,149.90 48.83,147.77 48.40,144.80"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" disallow="pedestrian" speed="5.37" length="5.81" shape="51.60,144.80 51.83,146.38 52.50,147.50 53.62,148.18 55.20,148.40"/>
    </edge>
    <edge id=":4_c0" function="crossing" crossingEdges="4to3 3to4">
        <lane id=":4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="53.20,146.80 53.20,153.20" outlineShape="55.20,146.70 55.20,153.30 51.20,154.64 52.02,154.91 55.20,155.20 55.20,153.20 51.20,153.20 51.20,146.80 53.20,144.80 53.26,145.41 53.42,145.91 53.70,146.30 54.09,146.58 54.59,146.74"/>
    </edge>
    <edge id=":4_w0" function="walkingarea">
        <lane id=":4_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.91" width="4.00" shape="46.80,144.80 44.80,144.80 45.09,147.98 45.96,150.58 47.40,152.60 49.42,154.04 52.02,154.91 55.20,155.20 55.20,153.20 52.63,152.97 50.53,152.27 48.90,151.10 47.73,149.47 47.03,147.37"/>
    </edge>
    <edge id=":4_w1" function="walkingarea">
        <lane id=":4_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.96" width="4.00" shape="55.20,146.80 55.20,144.80 53.20,144.80 53.26,145.41 53.42,145.91 53.70,146.30 54.09,146.58 54.59,146.74"/>
    </edge>

    <edge id="1to2" from="1" to="2" priority="-1">
        <lane id="1to2_0" index="0" allow="pedestrian" speed="8.00" length="78.25" width="2.00" shape="64.55,45.80 142.80,45.80"/>
        <lane id="1to2_1" index="1" disallow="pedestrian" speed="8.00" length="78.25" shape="64.55,48.40 142.80,48.40"/>
    </edge>
    <edge id="1to3" from="1" to="3" priority="-1">
        <lane id="1to3_0" index="0" allow="pedestrian" speed="8.00" length="112.31" width="2.00" shape="63.26,57.32 142.68,136.74"/>
        <lane id="1to3_1" index="1" disallow="pedestrian" speed="8.00" length="112.31" shape="61.42,59.16 140.84,138.58"/>
    </edge>
    <edge id="1to4" from="1" to="4" priority="-1">
        <lane id="1to4_0" index="0" allow="pedestrian" speed="8.00" length="80.25" width="2.00" shape="54.20,64.55 54.20,144.80"/>
        <lane id="1to4_1" index="1" disallow="pedestrian" speed="8.00" length="80.25" shape="51.60,64.55 51.60,144.80"/>
    </edge>
    <edge id="2to1" from="2" to="1" priority="-1">
        <lane id="2to1_0" index="0" allow="pedestrian" speed="8.00" length="78.25" width="2.00" shape="142.80,54.20 64.55,54.20"/>
        <lane id="2to1_1" index="1" disallow="pedestrian" speed="8.00" length="78.25" shape="142.80,51.60 64.55,51.60"/>
    </edge>
    <edge id="2to3" from="2" to="3" priority="-1">
        <lane id="2to3_0" index="0" allow="pedestrian" speed="8.00" length="78.25" width="2.00" shape="154.20,57.20 154.20,135.45"/>
        <lane id="2to3_1" index="1" disallow="pedestrian" speed="8.00" length="78.25" shape="151.60,57.20 151.60,135.45"/>
    </edge>
    <edge id="2to5" from="2" to="5" priority="-1">
        <lane id="2to5_0" index="0" allow="pedestrian" speed="1.50" length="73.30" width="3.00" shape="156.70,48.50 230.00,48.50"/>
    </edge>
    <edge id="3to1" from="3" to="1" priority="-1">
        <lane id="3to1_0" index="0" allow="pedestrian" speed="8.00" length="112.31" width="2.00" shape="136.74,142.68 57.32,63.26"/>
        <lane id="3to1_1" index="1" disallow="pedestrian" speed="8.00" length="112.31" shape="138.58,140.84 59.16,61.42"/>
    </edge>
    <edge id="3to2" from="3" to="2" priority="-1">
        <lane id="3to2_0" index="0" allow="pedestrian" speed="8.00" length="78.25" width="2.00" shape="145.80,135.45 145.80,57.20"/>
        <lane id="3to2_1" index="1" disallow="pedestrian" speed="8.00" length="78.25" shape="148.40,135.45 148.40,57.20"/>
    </edge>
    <edge id="3to4" from="3" to="4" priority="-1">
        <lane id="3to4_0" index="0" allow="pedestrian" speed="8.00" length="80.25" width="2.00" shape="135.45,154.20 55.20,154.20"/>
        <lane id="3to4_1" index="1" disallow="pedestrian" speed="8.00" length="80.25" shape="135.45,151.60 55.20,151.60"/>
    </edge>
    <edge id="4to1" from="4" to="1" priority="-1">
        <lane id="4to1_0" index="0" allow="pedestrian" speed="8.00" length="80.25" width="2.00" shape="45.80,144.80 45.80,64.55"/>
        <lane id="4to1_1" index="1" disallow="pedestrian" speed="8.00" length="80.25" shape="48.40,144.80 48.40,64.55"/>
    </edge>
    <edge id="4to3" from="4" to="3" priority="-1">
        <lane id="4to3_0" index="0" allow="pedestrian" speed="8.00" length="80.25" width="2.00" shape="55.20,145.80 135.45,145.80"/>
        <lane id="4to3_1" index="1" disallow="pedestrian" speed="8.00" length="80.25" shape="55.20,148.40 135.45,148.40"/>
    </edge>

    <junction id="1" type="right_before_left" x="50.00" y="50.00" incLanes="4to1_0 4to1_1 3to1_0 3to1_1 2to1_0 2to1_1 :1_w1_0 :1_w2_0 :1_w0_0" intLanes=":1_0_0 :1_1_0 :1_2_0 :1_3_0 :1_4_0 :1_5_0 :1_6_0 :1_7_0 :1_8_0 :1_c0_0 :1_c1_0 :1_c2_0" shape="44.80,64.55 55.20,64.55 55.36,63.60 55.55,63.41 55.83,63.40 56.18,63.59 56.61,63.97 63.97,56.61 63.40,55.83 63.41,55.55 63.60,55.36 63.98,55.24 64.55,55.20 64.55,44.80 58.52,45.35 53.58,46.99 49.74,49.74 46.99,53.58 45.35,58.52">
        <request index="0"  response="000000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="001000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="010000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="000000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000010000111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111000001" foes="000111010001" cont="0"/>
    </junction>
    <junction id="2" type="right_before_left" x="150.00" y="50.00" incLanes="3to2_0 3to2_1 1to2_0 1to2_1 :2_w1_0" intLanes=":2_0_0 :2_1_0 :2_c0_0" shape="144.80,57.20 155.20,57.20 155.24,55.00 155.37,53.20 155.57,51.80 155.87,50.80 156.24,50.20 156.70,50.00 156.70,47.00 153.72,46.84 151.53,46.43 147.97,45.37 145.78,44.96 142.80,44.80 142.80,55.20 143.91,55.42 144.30,55.70 144.58,56.09 144.74,56.59">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="3" type="right_before_left" x="150.00" y="150.00" incLanes="2to3_0 2to3_1 1to3_0 1to3_1 4to3_0 4to3_1 :3_w1_0 :3_w2_0 :3_w0_0" intLanes=":3_0_0 :3_1_0 :3_2_0 :3_3_0 :3_4_0 :3_5_0 :3_6_0 :3_7_0 :3_8_0 :3_c0_0 :3_c1_0 :3_c2_0" shape="155.20,135.45 144.80,135.45 144.64,136.40 144.45,136.59 144.17,136.60 143.82,136.41 143.39,136.03 136.03,143.39 136.60,144.17 136.59,144.45 136.40,144.64 136.02,144.76 135.45,144.80 135.45,155.20 141.48,154.65 146.42,153.01 150.26,150.26 153.01,146.42 154.65,141.48">
        <request index="0"  response="000000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="001000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="010000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="000000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000010000111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111000001" foes="000111010001" cont="0"/>
    </junction>
    <junction id="4" type="priority" x="50.00" y="150.00" incLanes="3to4_0 3to4_1 1to4_0 1to4_1 :4_w1_0" intLanes=":4_0_0 :4_1_0 :4_c0_0" shape="55.20,155.20 55.20,144.80 44.80,144.80 45.09,147.98 45.96,150.58 47.40,152.60 49.42,154.04 52.02,154.91">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="5" type="dead_end" x="230.00" y="50.00" incLanes="2to5_0" intLanes="" shape="230.00,47.00 230.00,50.00"/>

    <connection from="1to2" to="2to3" fromLane="1" toLane="1" via=":2_1_0" dir="l" state="="/>
    <connection from="1to3" to="3to2" fromLane="1" toLane="1" via=":3_3_0" dir="r" state="="/>
    <connection from="1to3" to="3to4" fromLane="1" toLane="1" via=":3_4_0" dir="l" state="="/>
    <connection from="1to3" to="3to1" fromLane="1" toLane="1" via=":3_5_0" dir="t" state="="/>
    <connection from="1to4" to="4to3" fromLane="1" toLane="1" via=":4_1_0" dir="r" state="m"/>
    <connection from="2to1" to="1to3" fromLane="1" toLane="1" via=":1_6_0" dir="r" state="="/>
    <connection from="2to1" to="1to4" fromLane="1" toLane="1" via=":1_7_0" dir="R" state="="/>
    <connection from="2to1" to="1to2" fromLane="1" toLane="1" via=":1_8_0" dir="t" state="="/>
    <connection from="2to3" to="3to4" fromLane="1" toLane="1" via=":3_0_0" dir="L" state="M"/>
    <connection from="2to3" to="3to1" fromLane="1" toLane="1" via=":3_1_0" dir="l" state="="/>
    <connection from="2to3" to="3to2" fromLane="1" toLane="1" via=":3_2_0" dir="t" state="="/>
    <connection from="3to1" to="1to4" fromLane="1" toLane="1" via=":1_3_0" dir="r" state="="/>
    <connection from="3to1" to="1to2" fromLane="1" toLane="1" via=":1_4_0" dir="l" state="="/>
    <connection from="3to1" to="1to3" fromLane="1" toLane="1" via=":1_5_0" dir="t" state="="/>
    <connection from="3to2" to="2to1" fromLane="1" toLane="1" via=":2_0_0" dir="r" state="M"/>
    <connection from="3to4" to="4to1" fromLane="1" toLane="1" via=":4_0_0" dir="l" state="M"/>
    <connection from="4to1" to="1to2" fromLane="1" toLane="1" via=":1_0_0" dir="L" state="M"/>
    <connection from="4to1" to="1to3" fromLane="1" toLane="1" via=":1_1_0" dir="l" state="="/>
    <connection from="4to1" to="1to4" fromLane="1" toLane="1" via=":1_2_0" dir="t" state="="/>
    <connection from="4to3" to="3to1" fromLane="1" toLane="1" via=":3_6_0" dir="r" state="="/>
    <connection from="4to3" to="3to2" fromLane="1" toLane="1" via=":3_7_0" dir="R" state="="/>
    <connection from="4to3" to="3to4" fromLane="1" toLane="1" via=":3_8_0" dir="t" state="="/>

    <connection from=":1_0" to="1to2" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":1_1" to="1to3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_2" to="1to4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1_3" to="1to4" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1_4" to="1to2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_5" to="1to3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":1_6" to="1to3" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":1_7" to="1to4" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":1_8" to="1to2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":2_0" to="2to1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_1" to="2to3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3_0" to="3to4" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":3_1" to="3to1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3_2" to="3to2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":3_3" to="3to2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":3_4" to="3to4" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3_5" to="3to1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":3_6" to="3to1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":3_7" to="3to2" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":3_8" to="3to4" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":4_0" to="4to1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":4_1" to="4to3" fromLane="0" toLane="1" dir="r" state="M"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_c2" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to=":1_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1_w0" to="1to2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4to1" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1_w1" to="1to4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3to1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w2" to=":1_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1_w2" to="1to3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2to1" to=":1_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to="2to1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3to2" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w1" to="2to3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to="2to5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1to2" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_c0" to=":3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_c1" to=":3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_c2" to=":3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_w0" to=":3_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":3_w0" to="3to4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2to3" to=":3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_w1" to=":3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":3_w1" to="3to2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1to3" to=":3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_w2" to=":3_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":3_w2" to="3to1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4to3" to=":3_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c0" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w0" to="4to1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3to4" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w1" to=":4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":4_w1" to="4to3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1to4" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
