<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T02:19:50.067997+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="sumo_net/maps/loop/loop.nod.xml"/>
        <edge-files value="sumo_net/maps/loop/loop.edg.xml"/>
    </input>

    <output>
        <output-file value="loop.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="100.00,100.00,218.02,202.21" origBoundary="100.00,100.00,218.02,202.21" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="7.25" length="16.07" shape="103.12,108.60 101.28,104.14 101.65,100.95 104.22,99.04 109.01,98.40"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="5.47" length="2.31" shape="109.01,101.60 106.71,101.91"/>
    </edge>
    <edge id=":1_2" function="internal">
        <lane id=":1_2_0" index="0" disallow="pedestrian" speed="5.47" length="6.19" shape="106.71,101.91 106.47,101.94 105.11,102.95 104.91,104.64 105.89,107.00"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="1to3 3to1">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="106.27,104.47 100.73,107.67" outlineShape="107.27,106.20 101.73,109.40 99.38,106.14 99.21,107.44 100.00,110.40 101.73,109.40 99.73,105.94 105.27,102.74 107.59,103.42 107.27,103.53 106.84,103.95 106.70,104.53 106.84,105.28"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.00" width="4.00" shape="109.01,96.80 109.01,94.80 106.05,95.59 103.34,97.69 101.13,100.65 99.67,104.04 99.21,107.44 100.00,110.40 101.73,109.40 101.09,107.01 101.46,104.27 102.64,101.52 104.43,99.13 106.62,97.44"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="107.27,106.20 109.01,105.20 109.01,103.20 108.00,103.28 107.27,103.53 106.84,103.95 106.70,104.53 106.84,105.28"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="7.25" length="16.07" shape="209.01,98.40 213.80,99.04 216.37,100.95 216.74,104.14 214.90,108.60"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="pedestrian" speed="5.47" length="2.31" shape="212.13,107.00 213.01,104.86"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="pedestrian" speed="5.47" length="6.19" shape="213.01,104.86 213.11,104.64 212.91,102.95 211.55,101.94 209.01,101.60"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="2to1 1to2">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="211.01,103.20 211.01,96.80" outlineShape="209.01,103.30 209.01,96.70 213.01,96.40 211.97,95.59 209.01,94.80 209.01,96.80 213.01,96.80 213.01,103.20 211.26,104.86 211.32,104.53 211.18,103.95 210.75,103.53 210.02,103.28"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.00" width="4.00" shape="216.29,109.40 218.02,110.40 218.81,107.44 218.35,104.04 216.89,100.65 214.68,97.69 211.97,95.59 209.01,94.80 209.01,96.80 211.40,97.44 213.59,99.13 215.38,101.52 216.56,104.27 216.93,107.01"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="209.01,103.20 209.01,105.20 210.75,106.20 211.18,105.28 211.32,104.53 211.18,103.95 210.75,103.53 210.02,103.28"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" disallow="pedestrian" speed="7.25" length="16.07" shape="164.90,195.21 161.95,199.03 159.01,200.31 156.07,199.03 153.12,195.21"/>
    </edge>
    <edge id=":3_1" function="internal">
        <lane id=":3_1_0" index="0" disallow="pedestrian" speed="5.47" length="2.31" shape="155.89,193.61 157.30,195.44"/>
    </edge>
    <edge id=":3_2" function="internal">
        <lane id=":3_2_0" index="0" disallow="pedestrian" speed="5.47" length="6.19" shape="157.30,195.44 157.45,195.63 159.01,196.31 160.57,195.63 162.13,193.61"/>
    </edge>
    <edge id=":3_c0" function="crossing" crossingEdges="3to2 2to3">
        <lane id=":3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="159.74,194.54 165.28,197.74" outlineShape="160.74,192.81 166.28,196.01 164.63,199.68 165.85,199.18 168.02,197.01 166.37,196.06 164.28,199.47 158.74,196.27 158.18,193.92 158.43,194.14 159.01,194.31 159.59,194.14 160.16,193.64"/>
    </edge>
    <edge id=":3_w0" function="walkingarea">
        <lane id=":3_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.00" width="4.00" shape="151.74,196.01 150.00,197.01 152.17,199.18 155.34,200.48 159.01,200.91 162.68,200.48 165.85,199.18 168.02,197.01 166.28,196.01 164.53,197.76 161.97,198.81 159.01,199.16 156.05,198.81 153.49,197.76"/>
    </edge>
    <edge id=":3_w1" function="walkingarea">
        <lane id=":3_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.24" width="4.00" shape="160.74,192.81 159.01,191.81 157.28,192.81 157.86,193.64 158.43,194.14 159.01,194.31 159.59,194.14 160.16,193.64"/>
    </edge>

    <edge id="1to2" from="1" to="2" priority="-1">
        <lane id="1to2_0" index="0" allow="pedestrian" speed="8.00" length="100.01" width="2.00" shape="109.01,95.80 209.01,95.80"/>
        <lane id="1to2_1" index="1" disallow="pedestrian" speed="8.00" length="100.01" shape="109.01,98.40 209.01,98.40"/>
    </edge>
    <edge id="1to3" from="1" to="3" priority="-1">
        <lane id="1to3_0" index="0" allow="pedestrian" speed="8.00" length="100.01" width="2.00" shape="108.14,105.70 158.14,192.31"/>
        <lane id="1to3_1" index="1" disallow="pedestrian" speed="8.00" length="100.01" shape="105.89,107.00 155.89,193.61"/>
    </edge>
    <edge id="2to1" from="2" to="1" priority="-1">
        <lane id="2to1_0" index="0" allow="pedestrian" speed="8.00" length="100.01" width="2.00" shape="209.01,104.20 109.01,104.20"/>
        <lane id="2to1_1" index="1" disallow="pedestrian" speed="8.00" length="100.01" shape="209.01,101.60 109.01,101.60"/>
    </edge>
    <edge id="2to3" from="2" to="3" priority="-1">
        <lane id="2to3_0" index="0" allow="pedestrian" speed="8.00" length="100.01" width="2.00" shape="217.15,109.90 167.15,196.51"/>
        <lane id="2to3_1" index="1" disallow="pedestrian" speed="8.00" length="100.01" shape="214.90,108.60 164.90,195.21"/>
    </edge>
    <edge id="3to1" from="3" to="1" priority="-1">
        <lane id="3to1_0" index="0" allow="pedestrian" speed="8.00" length="100.01" width="2.00" shape="150.87,196.51 100.87,109.90"/>
        <lane id="3to1_1" index="1" disallow="pedestrian" speed="8.00" length="100.01" shape="153.12,195.21 103.12,108.60"/>
    </edge>
    <edge id="3to2" from="3" to="2" priority="-1">
        <lane id="3to2_0" index="0" allow="pedestrian" speed="8.00" length="100.01" width="2.00" shape="159.88,192.31 209.88,105.70"/>
        <lane id="3to2_1" index="1" disallow="pedestrian" speed="8.00" length="100.01" shape="162.13,193.61 212.13,107.00"/>
    </edge>

    <junction id="1" type="priority" x="100.00" y="100.00" incLanes="3to1_0 3to1_1 2to1_0 2to1_1 :1_w1_0" intLanes=":1_0_0 :1_2_0 :1_c0_0" shape="100.00,110.40 109.01,105.20 109.01,94.80 103.75,95.23 100.00,96.53 97.75,98.70 97.00,101.73 97.75,105.63">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="2" type="priority" x="218.02" y="100.00" incLanes="1to2_0 1to2_1 3to2_0 3to2_1 :2_w1_0" intLanes=":2_0_0 :2_2_0 :2_c0_0" shape="209.01,94.80 209.01,105.20 218.02,110.40 220.27,105.63 221.02,101.73 220.27,98.70 218.02,96.53 214.27,95.23">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="3" type="priority" x="159.01" y="202.21" incLanes="2to3_0 2to3_1 1to3_0 1to3_1 :3_w1_0" intLanes=":3_0_0 :3_2_0 :3_c0_0" shape="168.02,197.01 159.01,191.81 150.00,197.01 153.01,201.34 156.01,203.94 159.01,204.81 162.01,203.94 165.01,201.34">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>

    <junction id=":1_2_0" type="internal" x="106.71" y="101.91" incLanes=":1_1_0" intLanes=":1_c0_0"/>
    <junction id=":2_2_0" type="internal" x="213.01" y="104.86" incLanes=":2_1_0" intLanes=":2_c0_0"/>
    <junction id=":3_2_0" type="internal" x="157.30" y="195.44" incLanes=":3_1_0" intLanes=":3_c0_0"/>

    <connection from="1to2" to="2to3" fromLane="1" toLane="1" via=":2_0_0" dir="l" state="M"/>
    <connection from="1to3" to="3to2" fromLane="1" toLane="1" via=":3_1_0" dir="r" state="m"/>
    <connection from="2to1" to="1to3" fromLane="1" toLane="1" via=":1_1_0" dir="r" state="m"/>
    <connection from="2to3" to="3to1" fromLane="1" toLane="1" via=":3_0_0" dir="l" state="M"/>
    <connection from="3to1" to="1to2" fromLane="1" toLane="1" via=":1_0_0" dir="l" state="M"/>
    <connection from="3to2" to="2to1" fromLane="1" toLane="1" via=":2_1_0" dir="r" state="m"/>

    <connection from=":1_0" to="1to2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_1" to="1to3" fromLane="0" toLane="1" via=":1_2_0" dir="r" state="m"/>
    <connection from=":1_2" to="1to3" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":2_0" to="2to3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_1" to="2to1" fromLane="0" toLane="1" via=":2_2_0" dir="r" state="m"/>
    <connection from=":2_2" to="2to1" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":3_0" to="3to1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":3_1" to="3to2" fromLane="0" toLane="1" via=":3_2_0" dir="r" state="m"/>
    <connection from=":3_2" to="3to2" fromLane="0" toLane="1" dir="r" state="m"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to="1to2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3to1" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1_w1" to="1to3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2to1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to="2to3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1to2" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w1" to="2to1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3to2" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_c0" to=":3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_w0" to="3to1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2to3" to=":3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_w1" to=":3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":3_w1" to="3to2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1to3" to=":3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
