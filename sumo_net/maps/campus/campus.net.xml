<?xml version="1.0" encoding="UTF-8"?>

<!-- generated on 2026-12-15T02:19:49.475691+00:00 by Eclipse SUMO netconvert 1.28.0
<netconvertConfiguration xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/netconvertConfiguration.xsd">

    <input>
        <node-files value="sumo_net/maps/campus/campus.nod.xml"/>
        <edge-files value="sumo_net/maps/campus/campus.edg.xml"/>
    </input>

    <output>
        <output-file value="campus.net.xml"/>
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

    <location netOffset="0.00,0.00" convBoundary="60.00,38.00,800.00,668.00" origBoundary="60.00,38.00,800.00,668.00" projParameter="!"/>

    <edge id=":1_0" function="internal">
        <lane id=":1_0_0" index="0" disallow="pedestrian" speed="7.25" length="8.14" shape="58.40,63.52 58.67,61.40 59.47,59.64 60.80,58.24 62.67,57.21"/>
    </edge>
    <edge id=":1_1" function="internal">
        <lane id=":1_1_0" index="0" disallow="pedestrian" speed="5.47" length="4.31" shape="63.86,60.18 62.87,60.73 62.17,61.47 61.74,62.40 61.60,63.52"/>
    </edge>
    <edge id=":1_c0" function="crossing" crossingEdges="1to6 6to1">
        <lane id=":1_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="63.20,61.52 56.80,61.52" outlineShape="63.20,63.52 56.80,63.52 55.47,59.52 54.98,61.30 54.80,63.52 56.80,63.52 56.80,59.52 63.20,59.52 64.46,61.66 64.07,61.85 63.76,62.09 63.51,62.38 63.34,62.71 63.23,63.09"/>
    </edge>
    <edge id=":1_w0" function="walkingarea">
        <lane id=":1_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.03" width="4.00" shape="62.08,55.72 61.34,53.86 59.34,54.86 57.71,56.10 56.43,57.59 55.53,59.32 54.98,61.30 54.80,63.52 56.80,63.52 56.95,61.72 57.39,60.13 58.12,58.73 59.15,57.53 60.47,56.52"/>
    </edge>
    <edge id=":1_w1" function="walkingarea">
        <lane id=":1_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.77" width="4.00" shape="63.20,63.52 65.20,63.52 64.46,61.66 64.07,61.85 63.76,62.09 63.51,62.38 63.34,62.71 63.23,63.09"/>
    </edge>
    <edge id=":10_0" function="internal">
        <lane id=":10_0_0" index="0" disallow="pedestrian" speed="7.02" length="11.88" shape="588.40,220.91 588.02,217.00 586.87,214.34 584.97,212.92 582.30,212.75"/>
    </edge>
    <edge id=":10_1" function="internal">
        <lane id=":10_1_0" index="0" disallow="pedestrian" speed="7.80" length="18.69" shape="588.40,220.91 589.14,215.36 591.37,212.35 595.09,211.89 600.29,213.98"/>
    </edge>
    <edge id=":10_2" function="internal">
        <lane id=":10_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="588.40,220.91 589.20,219.71 590.00,219.31 590.80,219.71 591.60,220.91"/>
    </edge>
    <edge id=":10_3" function="internal">
        <lane id=":10_3_0" index="0" disallow="pedestrian" speed="6.18" length="11.18" shape="598.71,216.76 595.60,215.51 593.38,215.79 592.04,217.59 591.60,220.91"/>
    </edge>
    <edge id=":10_4" function="internal">
        <lane id=":10_4_0" index="0" disallow="pedestrian" speed="8.00" length="17.45" shape="598.71,216.76 594.22,214.21 590.88,212.74 587.36,212.27 582.30,212.75"/>
    </edge>
    <edge id=":10_5" function="internal">
        <lane id=":10_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="598.71,216.76 598.06,215.48 598.11,214.58 598.85,214.08 600.29,213.98"/>
    </edge>
    <edge id=":10_6" function="internal">
        <lane id=":10_6_0" index="0" disallow="pedestrian" speed="8.00" length="19.59" shape="581.83,209.58 587.52,209.03 591.48,209.51 595.24,211.13 600.29,213.98"/>
    </edge>
    <edge id=":10_7" function="internal">
        <lane id=":10_7_0" index="0" disallow="pedestrian" speed="8.00" length="17.57" shape="581.83,209.58 586.11,209.75 589.16,211.70 590.99,215.42 591.60,220.91"/>
    </edge>
    <edge id=":10_8" function="internal">
        <lane id=":10_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="581.83,209.58 583.14,210.20 583.65,210.93 583.37,211.78 582.30,212.75"/>
    </edge>
    <edge id=":10_c0" function="crossing" crossingEdges="10to15 15to10">
        <lane id=":10_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="593.20,218.91 586.80,218.91" outlineShape="593.20,220.91 586.80,220.91 586.68,218.73 586.33,216.98 586.80,216.91 593.20,216.91 595.29,217.28 594.38,217.51 593.73,218.19 593.33,219.33"/>
    </edge>
    <edge id=":10_c1" function="crossing" crossingEdges="10to11 11to10">
        <lane id=":10_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="599.33,211.60 596.18,217.17" outlineShape="601.12,212.50 597.88,218.24 596.48,217.49 595.30,217.27 594.38,217.51 593.73,218.19 594.44,216.19 597.59,210.62"/>
    </edge>
    <edge id=":10_c2" function="crossing" crossingEdges="10to9 9to10">
        <lane id=":10_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="584.51,214.04 583.58,207.71" outlineShape="582.53,214.33 581.60,208.00 585.29,205.57 581.31,206.02 581.60,208.00 585.56,207.42 586.49,213.75 585.93,216.11 585.73,215.66 584.90,214.78 583.84,214.34"/>
    </edge>
    <edge id=":10_w0" function="walkingarea">
        <lane id=":10_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.79" width="4.00" shape="582.53,214.33 582.82,216.31 584.80,220.91 586.80,220.91 586.68,218.73 586.33,216.98 585.73,215.66 584.90,214.78 583.84,214.34"/>
    </edge>
    <edge id=":10_w1" function="walkingarea">
        <lane id=":10_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="593.20,220.91 595.20,220.91 596.94,219.90 597.93,218.16 596.48,217.49 595.30,217.27 594.38,217.51 593.73,218.19 593.33,219.33"/>
    </edge>
    <edge id=":10_w2" function="walkingarea">
        <lane id=":10_w2_0" index="0" allow="pedestrian" speed="2.78" length="13.04" width="4.00" shape="601.07,212.58 602.06,210.84 598.19,208.68 595.01,207.08 592.13,206.04 589.15,205.53 585.68,205.53 581.31,206.02 581.60,208.00 585.88,207.49 589.11,207.45 591.78,207.90 594.36,208.88 597.30,210.43"/>
    </edge>
    <edge id=":11_0" function="internal">
        <lane id=":11_0_0" index="0" disallow="pedestrian" speed="8.00" length="13.36" shape="640.83,242.02 637.76,239.51 635.61,237.85 633.33,236.37 629.90,234.39"/>
    </edge>
    <edge id=":11_1" function="internal">
        <lane id=":11_1_0" index="0" disallow="pedestrian" speed="7.94" length="14.66" shape="640.83,242.02 638.09,239.03 637.04,235.93 637.66,232.71 639.98,229.39"/>
    </edge>
    <edge id=":11_2" function="internal">
        <lane id=":11_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="640.83,242.02 640.41,240.64 640.61,239.76 641.42,239.40 642.86,239.54"/>
    </edge>
    <edge id=":11_3" function="internal">
        <lane id=":11_3_0" index="0" disallow="pedestrian" speed="6.44" length="9.25" shape="642.32,231.57 640.86,233.67 640.46,235.70 641.13,237.65 642.86,239.54"/>
    </edge>
    <edge id=":11_4" function="internal">
        <lane id=":11_4_0" index="0" disallow="pedestrian" speed="8.00" length="13.86" shape="642.32,231.57 639.29,234.16 636.21,235.50 633.08,235.57 629.90,234.39"/>
    </edge>
    <edge id=":11_5" function="internal">
        <lane id=":11_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="642.32,231.57 640.91,231.90 640.06,231.65 639.74,230.81 639.98,229.39"/>
    </edge>
    <edge id=":11_6" function="internal">
        <lane id=":11_6_0" index="0" disallow="pedestrian" speed="7.30" length="9.55" shape="631.48,231.61 633.59,232.36 635.71,232.24 637.84,231.25 639.98,229.39"/>
    </edge>
    <edge id=":11_7" function="internal">
        <lane id=":11_7_0" index="0" disallow="pedestrian" speed="8.00" length="13.90" shape="631.48,231.61 635.05,233.67 637.42,235.21 639.66,236.93 642.86,239.54"/>
    </edge>
    <edge id=":11_8" function="internal">
        <lane id=":11_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="631.48,231.61 632.13,232.89 632.08,233.79 631.34,234.29 629.90,234.39"/>
    </edge>
    <edge id=":11_c0" function="crossing" crossingEdges="11to17 17to11">
        <lane id=":11_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="642.32,237.03 638.27,241.99" outlineShape="643.87,238.30 639.82,243.25 637.67,241.49 636.72,240.73 640.77,235.77 642.39,234.38 642.28,234.63 642.17,235.58 642.41,236.51 642.97,237.42"/>
    </edge>
    <edge id=":11_c1" function="crossing" crossingEdges="11to5 5to11">
        <lane id=":11_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="637.44,229.76 642.12,234.12" outlineShape="638.81,228.29 643.49,232.66 642.72,233.65 642.28,234.63 642.17,235.58 642.41,236.51 642.55,236.74 640.76,235.58 636.08,231.22 635.43,230.62 636.56,230.14 637.67,229.37"/>
    </edge>
    <edge id=":11_c2" function="crossing" crossingEdges="11to10 10to11">
        <lane id=":11_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="630.86,236.77 634.01,231.20" outlineShape="629.12,235.78 632.26,230.21 633.31,230.65 634.38,230.78 635.46,230.61 636.56,230.14 637.12,229.75 632.57,237.80 631.53,237.17"/>
    </edge>
    <edge id=":11_w0" function="walkingarea">
        <lane id=":11_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.08" width="4.00" shape="629.12,235.78 628.13,237.53 638.56,244.80 639.82,243.25 637.67,241.49 636.06,240.20 634.70,239.18 633.29,238.23 631.53,237.17"/>
    </edge>
    <edge id=":11_w1" function="walkingarea">
        <lane id=":11_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="643.87,238.30 645.14,236.75 644.95,234.02 643.49,232.66 642.72,233.65 642.28,234.63 642.17,235.58 642.41,236.51 642.97,237.42"/>
    </edge>
    <edge id=":11_w2" function="walkingarea">
        <lane id=":11_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.99" width="4.00" shape="638.81,228.29 637.34,226.93 633.25,228.47 632.26,230.21 633.31,230.65 634.38,230.78 635.46,230.61 636.56,230.14 637.67,229.37"/>
    </edge>
    <edge id=":12_0" function="internal">
        <lane id=":12_0_0" index="0" disallow="pedestrian" speed="8.00" length="14.40" shape="58.40,367.20 58.40,352.80"/>
    </edge>
    <edge id=":12_1" function="internal">
        <lane id=":12_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="58.40,367.20 58.95,363.35 60.60,360.60 63.35,358.95 67.20,358.40"/>
    </edge>
    <edge id=":12_2" function="internal">
        <lane id=":12_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="58.40,367.20 59.20,366.00 60.00,365.60 60.80,366.00 61.60,367.20"/>
    </edge>
    <edge id=":12_3" function="internal">
        <lane id=":12_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="67.20,361.60 64.75,361.95 63.00,363.00 61.95,364.75 61.60,367.20"/>
    </edge>
    <edge id=":12_4" function="internal">
        <lane id=":12_4_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="67.20,361.60 63.35,361.05 60.60,359.40 58.95,356.65 58.40,352.80"/>
    </edge>
    <edge id=":12_5" function="internal">
        <lane id=":12_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="67.20,361.60 66.00,360.80 65.60,360.00 66.00,359.20 67.20,358.40"/>
    </edge>
    <edge id=":12_6" function="internal">
        <lane id=":12_6_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="61.60,352.80 61.95,355.25 63.00,357.00 64.75,358.05 67.20,358.40"/>
    </edge>
    <edge id=":12_7" function="internal">
        <lane id=":12_7_0" index="0" disallow="pedestrian" speed="8.00" length="14.40" shape="61.60,352.80 61.60,367.20"/>
    </edge>
    <edge id=":12_8" function="internal">
        <lane id=":12_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="61.60,352.80 60.80,354.00 60.00,354.40 59.20,354.00 58.40,352.80"/>
    </edge>
    <edge id=":12_c0" function="crossing" crossingEdges="12to18 18to12">
        <lane id=":12_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="63.20,365.20 56.80,365.20" outlineShape="63.20,367.20 56.80,367.20 56.80,363.20 67.20,363.20 65.98,363.31 64.98,363.64 64.20,364.20 63.64,364.98 63.31,365.98"/>
    </edge>
    <edge id=":12_c1" function="crossing" crossingEdges="12to13 13to12">
        <lane id=":12_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="65.20,356.80 65.20,363.20" outlineShape="67.20,356.80 67.20,363.20 63.20,367.20 65.20,367.20 67.20,365.20 67.20,363.20 63.20,367.20 63.20,352.80 63.31,354.02 63.64,355.02 64.20,355.80 64.98,356.36 65.98,356.69"/>
    </edge>
    <edge id=":12_c2" function="crossing" crossingEdges="12to6 6to12">
        <lane id=":12_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="56.80,354.80 63.20,354.80" outlineShape="56.80,352.80 63.20,352.80 67.20,356.80 67.20,354.80 65.20,352.80 63.20,352.80 67.20,356.80 56.80,356.80"/>
    </edge>
    <edge id=":12_w0" function="walkingarea">
        <lane id=":12_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="56.80,356.80 56.80,352.80 54.80,352.80 54.80,367.20 56.80,367.20 56.80,363.20"/>
    </edge>
    <edge id=":12_w1" function="walkingarea">
        <lane id=":12_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="63.20,367.20 65.20,367.20 67.20,365.20 67.20,363.20 65.98,363.31 64.98,363.64 64.20,364.20 63.64,364.98 63.31,365.98"/>
    </edge>
    <edge id=":12_w2" function="walkingarea">
        <lane id=":12_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="67.20,356.80 67.20,354.80 65.20,352.80 63.20,352.80 63.31,354.02 63.64,355.02 64.20,355.80 64.98,356.36 65.98,356.69"/>
    </edge>
    <edge id=":13_0" function="internal">
        <lane id=":13_0_0" index="0" disallow="pedestrian" speed="8.00" length="19.19" shape="238.84,371.38 234.27,367.10 230.07,364.04 226.25,362.21 222.80,361.60"/>
    </edge>
    <edge id=":13_1" function="internal">
        <lane id=":13_1_0" index="0" disallow="pedestrian" speed="8.00" length="22.18" shape="238.84,371.38 234.26,366.86 231.00,363.15 229.05,358.91 228.40,352.80"/>
    </edge>
    <edge id=":13_2" function="internal">
        <lane id=":13_2_0" index="0" disallow="pedestrian" speed="8.00" length="22.54" shape="238.84,371.38 234.44,365.70 233.89,361.64 237.18,359.21 244.31,358.40"/>
    </edge>
    <edge id=":13_3" function="internal">
        <lane id=":13_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="238.84,371.38 238.57,369.96 238.87,369.11 239.72,368.84 241.13,369.14"/>
    </edge>
    <edge id=":13_4" function="internal">
        <lane id=":13_4_0" index="0" disallow="pedestrian" speed="6.25" length="13.10" shape="244.31,361.60 240.17,362.07 238.26,363.49 238.58,365.84 241.13,369.14"/>
    </edge>
    <edge id=":13_5" function="internal">
        <lane id=":13_5_0" index="0" disallow="pedestrian" speed="8.00" length="21.51" shape="244.31,361.60 222.80,361.60"/>
    </edge>
    <edge id=":13_6" function="internal">
        <lane id=":13_6_0" index="0" disallow="pedestrian" speed="8.00" length="20.26" shape="244.31,361.60 237.35,361.05 232.38,359.40 229.39,356.65 228.40,352.80"/>
    </edge>
    <edge id=":13_7" function="internal">
        <lane id=":13_7_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="244.31,361.60 243.11,360.80 242.71,360.00 243.11,359.20 244.31,358.40"/>
    </edge>
    <edge id=":13_8" function="internal">
        <lane id=":13_8_0" index="0" disallow="pedestrian" speed="8.00" length="15.22" shape="231.60,352.80 232.39,355.25 234.78,357.00 238.75,358.05 244.31,358.40"/>
    </edge>
    <edge id=":13_9" function="internal">
        <lane id=":13_9_0" index="0" disallow="pedestrian" speed="8.00" length="19.79" shape="231.60,352.80 232.16,358.39 233.89,361.98 236.86,365.06 241.13,369.14"/>
    </edge>
    <edge id=":13_10" function="internal">
        <lane id=":13_10_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="231.60,352.80 231.05,356.65 229.40,359.40 226.65,361.05 222.80,361.60"/>
    </edge>
    <edge id=":13_11" function="internal">
        <lane id=":13_11_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="231.60,352.80 230.80,354.00 230.00,354.40 229.20,354.00 228.40,352.80"/>
    </edge>
    <edge id=":13_12" function="internal">
        <lane id=":13_12_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="222.80,358.40 225.25,358.05 227.00,357.00 228.05,355.25 228.40,352.80"/>
    </edge>
    <edge id=":13_13" function="internal">
        <lane id=":13_13_0" index="0" disallow="pedestrian" speed="8.00" length="21.51" shape="222.80,358.40 244.31,358.40"/>
    </edge>
    <edge id=":13_14" function="internal">
        <lane id=":13_14_0" index="0" disallow="pedestrian" speed="8.00" length="21.73" shape="222.80,358.40 226.90,359.07 231.32,361.09 236.06,364.44 241.13,369.14"/>
    </edge>
    <edge id=":13_15" function="internal">
        <lane id=":13_15_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="222.80,358.40 224.00,359.20 224.40,360.00 224.00,360.80 222.80,361.60"/>
    </edge>
    <edge id=":13_c0" function="crossing" crossingEdges="13to21 21to13">
        <lane id=":13_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="240.88,366.59 236.29,371.06" outlineShape="242.28,368.03 237.69,372.49 237.62,372.56 237.69,372.49 234.82,369.70 234.90,369.62 239.49,365.16 240.99,363.84 240.44,364.41 240.41,365.35 241.03,366.55"/>
    </edge>
    <edge id=":13_c1" function="crossing" crossingEdges="13to14 14to13">
        <lane id=":13_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="242.31,356.80 242.31,363.20" outlineShape="244.31,356.80 244.31,363.20 242.39,363.33 241.09,363.74 240.44,364.41 240.42,365.20 240.31,363.20 240.31,356.80 240.31,356.62 240.92,356.69"/>
    </edge>
    <edge id=":13_c2" function="crossing" crossingEdges="13to7 7to13">
        <lane id=":13_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="226.80,354.80 233.20,354.80" outlineShape="226.70,352.80 233.30,352.80 233.51,354.02 234.43,355.02 235.76,355.69 233.20,356.80 226.80,356.80 224.69,356.47 225.02,356.36 225.80,355.80 226.36,355.02 226.69,354.02"/>
    </edge>
    <edge id=":13_c3" function="crossing" crossingEdges="13to12 12to13">
        <lane id=":13_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="224.80,363.20 224.80,356.80" outlineShape="222.80,363.20 222.80,356.80 226.80,352.80 224.80,352.80 222.80,354.80 222.80,356.80 226.80,352.80 226.80,364.14 224.84,363.46"/>
    </edge>
    <edge id=":13_w0" function="walkingarea">
        <lane id=":13_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.01" width="4.00" shape="222.80,363.20 222.80,365.20 236.26,373.89 237.69,372.49 234.76,369.65 232.02,367.33 229.45,365.52 227.05,364.23 224.84,363.46"/>
    </edge>
    <edge id=":13_w1" function="walkingarea">
        <lane id=":13_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="242.28,368.03 243.71,366.63 244.31,365.20 244.31,363.20 242.39,363.33 241.09,363.74 240.44,364.41 240.41,365.35 241.03,366.55"/>
    </edge>
    <edge id=":13_w2" function="walkingarea">
        <lane id=":13_w2_0" index="0" allow="pedestrian" speed="2.78" length="7.43" width="4.00" shape="244.31,356.80 244.31,354.80 235.20,352.80 233.20,352.80 233.51,354.02 234.43,355.02 235.98,355.80 238.14,356.36 240.92,356.69"/>
    </edge>
    <edge id=":13_w3" function="walkingarea">
        <lane id=":13_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="226.80,352.80 224.80,352.80 222.80,354.80 222.80,356.80 224.02,356.69 225.02,356.36 225.80,355.80 226.36,355.02 226.69,354.02"/>
    </edge>
    <edge id=":14_0" function="internal">
        <lane id=":14_0_0" index="0" disallow="pedestrian" speed="8.00" length="14.90" shape="409.07,361.60 394.18,361.60"/>
    </edge>
    <edge id=":14_1" function="internal">
        <lane id=":14_1_0" index="0" disallow="pedestrian" speed="7.80" length="16.56" shape="409.07,361.60 404.36,360.93 401.47,358.92 400.41,355.56 401.18,350.86"/>
    </edge>
    <edge id=":14_2" function="internal">
        <lane id=":14_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="409.07,361.60 407.87,360.80 407.47,360.00 407.87,359.20 409.07,358.40"/>
    </edge>
    <edge id=":14_3" function="internal">
        <lane id=":14_3_0" index="0" disallow="pedestrian" speed="6.25" length="10.15" shape="404.23,351.82 403.76,354.70 404.41,356.75 406.18,357.99 409.07,358.40"/>
    </edge>
    <edge id=":14_4" function="internal">
        <lane id=":14_4_0" index="0" disallow="pedestrian" speed="8.00" length="15.06" shape="404.23,351.82 402.46,356.10 400.19,359.15 397.43,360.99 394.18,361.60"/>
    </edge>
    <edge id=":14_5" function="internal">
        <lane id=":14_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="404.23,351.82 403.11,352.72 402.23,352.87 401.58,352.25 401.18,350.86"/>
    </edge>
    <edge id=":14_6" function="internal">
        <lane id=":14_6_0" index="0" disallow="pedestrian" speed="8.00" length="11.00" shape="394.18,358.40 396.36,357.93 398.25,356.52 399.86,354.16 401.18,350.86"/>
    </edge>
    <edge id=":14_7" function="internal">
        <lane id=":14_7_0" index="0" disallow="pedestrian" speed="8.00" length="14.90" shape="394.18,358.40 409.07,358.40"/>
    </edge>
    <edge id=":14_8" function="internal">
        <lane id=":14_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="394.18,358.40 395.38,359.20 395.78,360.00 395.38,360.80 394.18,361.60"/>
    </edge>
    <edge id=":14_c0" function="crossing" crossingEdges="14to15 15to14">
        <lane id=":14_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="407.07,356.80 407.07,363.20" outlineShape="409.07,356.80 409.07,363.20 405.07,365.20 409.07,365.20 409.07,363.20 405.07,363.20 405.07,356.80 405.50,354.78 405.88,355.67 406.61,356.30 407.67,356.67"/>
    </edge>
    <edge id=":14_c1" function="crossing" crossingEdges="14to9 9to14">
        <lane id=":14_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="399.06,352.29 405.16,354.20" outlineShape="399.65,350.39 405.76,352.29 405.46,353.67 405.50,354.80 405.88,355.67 406.61,356.30 404.57,356.11 398.46,354.20 398.06,354.08 398.15,353.95 398.94,352.35"/>
    </edge>
    <edge id=":14_c2" function="crossing" crossingEdges="14to13 13to14">
        <lane id=":14_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="396.18,363.20 396.18,356.80" outlineShape="394.18,363.20 394.18,356.80 395.29,356.62 396.33,356.09 397.28,355.20 398.15,353.95 398.18,363.20"/>
    </edge>
    <edge id=":14_w0" function="walkingarea">
        <lane id=":14_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.36" width="4.00" shape="398.18,363.20 394.18,363.20 394.18,365.20 409.07,365.20 409.07,363.20 405.07,363.20"/>
    </edge>
    <edge id=":14_w1" function="walkingarea">
        <lane id=":14_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="409.07,356.80 409.07,354.80 407.67,352.89 405.76,352.29 405.46,353.67 405.50,354.80 405.88,355.67 406.61,356.30 407.67,356.67"/>
    </edge>
    <edge id=":14_w2" function="walkingarea">
        <lane id=":14_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.05" width="4.00" shape="399.65,350.39 397.74,349.79 394.18,354.80 394.18,356.80 395.29,356.62 396.33,356.09 397.28,355.20 398.15,353.95 398.94,352.35"/>
    </edge>
    <edge id=":15_0" function="internal">
        <lane id=":15_0_0" index="0" disallow="pedestrian" speed="8.00" length="10.79" shape="593.02,364.00 590.33,362.37 588.25,361.69 586.00,361.56 582.80,361.60"/>
    </edge>
    <edge id=":15_1" function="internal">
        <lane id=":15_1_0" index="0" disallow="pedestrian" speed="8.00" length="12.60" shape="593.02,364.00 591.00,362.12 589.56,359.62 588.69,356.52 588.40,352.80"/>
    </edge>
    <edge id=":15_2" function="internal">
        <lane id=":15_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="593.02,364.00 592.48,362.66 592.60,361.77 593.38,361.34 594.82,361.35"/>
    </edge>
    <edge id=":15_3" function="internal">
        <lane id=":15_3_0" index="0" disallow="pedestrian" speed="8.00" length="9.49" shape="591.60,352.80 591.80,355.72 592.41,358.12 593.41,359.99 594.82,361.35"/>
    </edge>
    <edge id=":15_4" function="internal">
        <lane id=":15_4_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="591.60,352.80 591.05,356.65 589.40,359.40 586.65,361.05 582.80,361.60"/>
    </edge>
    <edge id=":15_5" function="internal">
        <lane id=":15_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="591.60,352.80 590.80,354.00 590.00,354.40 589.20,354.00 588.40,352.80"/>
    </edge>
    <edge id=":15_6" function="internal">
        <lane id=":15_6_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="582.80,358.40 585.25,358.05 587.00,357.00 588.05,355.25 588.40,352.80"/>
    </edge>
    <edge id=":15_7" function="internal">
        <lane id=":15_7_0" index="0" disallow="pedestrian" speed="8.00" length="12.72" shape="582.80,358.40 586.57,358.37 589.22,358.57 591.66,359.42 594.82,361.35"/>
    </edge>
    <edge id=":15_8" function="internal">
        <lane id=":15_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="582.80,358.40 584.00,359.20 584.40,360.00 584.00,360.80 582.80,361.60"/>
    </edge>
    <edge id=":15_c0" function="crossing" crossingEdges="15to16 16to15">
        <lane id=":15_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="594.07,358.90 590.47,364.19" outlineShape="595.73,360.03 592.12,365.32 590.39,364.23 589.01,363.57 588.55,363.45 593.51,356.17 593.83,357.36 594.32,358.46 594.95,359.35"/>
    </edge>
    <edge id=":15_c1" function="crossing" crossingEdges="15to10 10to15">
        <lane id=":15_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="586.80,354.80 593.20,354.80" outlineShape="586.80,352.80 593.20,352.80 593.27,354.53 593.48,356.05 593.68,356.80 582.80,356.80 584.02,356.69 585.02,356.36 585.80,355.80 586.36,355.02 586.69,354.02"/>
    </edge>
    <edge id=":15_c2" function="crossing" crossingEdges="15to14 14to15">
        <lane id=":15_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="584.80,363.20 584.80,356.80" outlineShape="582.80,363.20 582.80,356.80 586.80,352.80 584.80,352.80 582.80,354.80 582.80,356.80 586.80,352.80 586.80,363.18 586.46,363.15 584.88,363.17"/>
    </edge>
    <edge id=":15_w0" function="walkingarea">
        <lane id=":15_w0_0" index="0" allow="pedestrian" speed="2.78" length="5.71" width="4.00" shape="582.80,363.20 582.80,365.20 590.99,366.97 592.12,365.32 590.39,364.23 589.01,363.57 587.77,363.25 586.46,363.15 584.88,363.17"/>
    </edge>
    <edge id=":15_w1" function="walkingarea">
        <lane id=":15_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.48" width="4.00" shape="595.73,360.03 596.85,358.38 595.20,352.80 593.20,352.80 593.27,354.53 593.48,356.05 593.83,357.36 594.32,358.46 594.95,359.35"/>
    </edge>
    <edge id=":15_w2" function="walkingarea">
        <lane id=":15_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="586.80,352.80 584.80,352.80 582.80,354.80 582.80,356.80 584.02,356.69 585.02,356.36 585.80,355.80 586.36,355.02 586.69,354.02"/>
    </edge>
    <edge id=":16_0" function="internal">
        <lane id=":16_0_0" index="0" disallow="pedestrian" speed="8.00" length="9.71" shape="633.54,397.53 632.91,394.52 632.04,392.08 630.93,390.21 629.58,388.92"/>
    </edge>
    <edge id=":16_1" function="internal">
        <lane id=":16_1_0" index="0" disallow="pedestrian" speed="7.97" length="14.42" shape="633.54,397.53 633.50,393.56 634.75,390.57 637.29,388.56 641.13,387.53"/>
    </edge>
    <edge id=":16_2" function="internal">
        <lane id=":16_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="633.54,397.53 634.15,396.22 634.88,395.71 635.73,395.98 636.70,397.04"/>
    </edge>
    <edge id=":16_3" function="internal">
        <lane id=":16_3_0" index="0" disallow="pedestrian" speed="6.47" length="9.14" shape="641.51,390.71 639.08,391.36 637.47,392.63 636.68,394.53 636.70,397.04"/>
    </edge>
    <edge id=":16_4" function="internal">
        <lane id=":16_4_0" index="0" disallow="pedestrian" speed="8.00" length="12.54" shape="641.51,390.71 637.82,391.21 635.17,391.36 632.70,390.74 629.58,388.92"/>
    </edge>
    <edge id=":16_5" function="internal">
        <lane id=":16_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="641.51,390.71 640.22,390.06 639.73,389.31 640.03,388.47 641.13,387.53"/>
    </edge>
    <edge id=":16_6" function="internal">
        <lane id=":16_6_0" index="0" disallow="pedestrian" speed="8.00" length="10.22" shape="631.38,386.28 633.93,387.72 635.95,388.16 638.12,387.97 641.13,387.53"/>
    </edge>
    <edge id=":16_7" function="internal">
        <lane id=":16_7_0" index="0" disallow="pedestrian" speed="8.00" length="12.32" shape="631.38,386.28 633.25,388.00 634.76,390.37 635.91,393.38 636.70,397.04"/>
    </edge>
    <edge id=":16_8" function="internal">
        <lane id=":16_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="631.38,386.28 631.92,387.62 631.80,388.50 631.02,388.94 629.58,388.92"/>
    </edge>
    <edge id=":16_c0" function="crossing" crossingEdges="16to23 23to16">
        <lane id=":16_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="637.98,394.82 631.65,395.80" outlineShape="638.28,396.80 631.96,397.77 631.61,395.92 631.19,394.31 631.03,393.87 631.35,393.82 637.68,392.85 639.81,392.88 639.53,393.01 638.83,393.66 638.39,394.51 638.21,395.56"/>
    </edge>
    <edge id=":16_c1" function="crossing" crossingEdges="16to17 17to16">
        <lane id=":16_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="638.95,386.18 639.72,392.53" outlineShape="640.94,385.94 641.70,392.30 640.49,392.56 639.53,393.01 638.83,393.66 638.39,394.51 638.34,394.82 637.73,392.77 636.97,386.42 637.57,386.46 639.05,386.22"/>
    </edge>
    <edge id=":16_c2" function="crossing" crossingEdges="16to15 15to16">
        <lane id=":16_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="630.33,391.37 633.94,386.08" outlineShape="628.68,390.24 632.28,384.96 633.87,385.92 635.17,386.42 636.05,386.53 631.03,393.89 630.68,392.93 630.10,391.80 629.43,390.90"/>
    </edge>
    <edge id=":16_w0" function="walkingarea">
        <lane id=":16_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.83" width="4.00" shape="628.68,390.24 627.55,391.90 629.98,398.08 631.96,397.77 631.61,395.92 631.19,394.31 630.68,392.93 630.10,391.80 629.43,390.90"/>
    </edge>
    <edge id=":16_w1" function="walkingarea">
        <lane id=":16_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="638.28,396.80 640.26,396.50 641.94,394.28 641.70,392.30 640.49,392.56 639.53,393.01 638.83,393.66 638.39,394.51 638.21,395.56"/>
    </edge>
    <edge id=":16_w2" function="walkingarea">
        <lane id=":16_w2_0" index="0" allow="pedestrian" speed="2.78" length="5.15" width="4.00" shape="640.94,385.94 640.70,383.96 633.41,383.30 632.28,384.96 633.87,385.92 635.17,386.42 636.34,386.56 637.57,386.46 639.05,386.22"/>
    </edge>
    <edge id=":17_0" function="internal">
        <lane id=":17_0_0" index="0" disallow="pedestrian" speed="7.83" length="14.80" shape="798.40,377.86 797.63,375.31 795.32,373.69 791.47,373.02 786.08,373.29"/>
    </edge>
    <edge id=":17_1" function="internal">
        <lane id=":17_1_0" index="0" disallow="pedestrian" speed="8.00" length="19.32" shape="798.40,377.86 797.75,374.22 795.80,370.41 792.54,366.41 787.98,362.25"/>
    </edge>
    <edge id=":17_2" function="internal">
        <lane id=":17_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="798.40,377.86 799.20,376.66 800.00,376.26 800.80,376.66 801.60,377.86"/>
    </edge>
    <edge id=":17_3" function="internal">
        <lane id=":17_3_0" index="0" disallow="pedestrian" speed="8.00" length="22.14" shape="790.00,359.77 795.08,364.45 798.70,369.03 800.88,373.50 801.60,377.86"/>
    </edge>
    <edge id=":17_4" function="internal">
        <lane id=":17_4_0" index="0" disallow="pedestrian" speed="7.99" length="22.43" shape="790.00,359.77 794.98,364.88 795.98,368.83 793.02,371.64 786.08,373.29"/>
    </edge>
    <edge id=":17_5" function="internal">
        <lane id=":17_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="790.00,359.77 790.43,361.15 790.23,362.02 789.42,362.38 787.98,362.25"/>
    </edge>
    <edge id=":17_6" function="internal">
        <lane id=":17_6_0" index="0" disallow="pedestrian" speed="6.24" length="13.05" shape="785.70,370.11 789.73,369.15 791.46,367.52 790.87,365.22 787.98,362.25"/>
    </edge>
    <edge id=":17_7" function="internal">
        <lane id=":17_7_0" index="0" disallow="pedestrian" speed="8.00" length="20.30" shape="785.70,370.11 792.65,369.88 797.62,371.09 800.61,373.75 801.60,377.86"/>
    </edge>
    <edge id=":17_8" function="internal">
        <lane id=":17_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="785.70,370.11 786.98,370.76 787.48,371.51 787.17,372.35 786.08,373.29"/>
    </edge>
    <edge id=":17_c0" function="crossing" crossingEdges="17to24 24to17">
        <lane id=":17_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="803.20,375.86 796.80,375.86" outlineShape="803.20,377.86 796.80,377.86 796.51,376.60 795.63,375.64 794.28,375.04 796.80,373.86 803.20,373.86 804.67,373.86 803.76,370.95 801.97,367.48 799.46,363.99 796.23,360.49 792.28,356.98 791.02,358.53 794.74,361.83 797.79,365.10 800.15,368.34 801.85,371.55 802.86,374.72"/>
    </edge>
    <edge id=":17_c1" function="crossing" crossingEdges="17to11 11to17">
        <lane id=":17_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="788.52,364.75 792.57,359.79" outlineShape="786.97,363.48 791.02,358.53 795.27,359.64 792.28,356.98 791.08,358.45 794.11,361.06 790.07,366.02 788.71,367.49 789.20,366.86 789.11,365.93 788.37,364.80"/>
    </edge>
    <edge id=":17_c2" function="crossing" crossingEdges="17to16 16to17">
        <lane id=":17_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="788.26,374.64 787.49,368.28" outlineShape="786.27,374.88 785.50,368.52 787.39,368.16 788.62,367.61 789.20,366.86 789.12,366.07 789.48,368.04 790.24,374.40 790.27,374.62 789.49,374.61"/>
    </edge>
    <edge id=":17_w0" function="walkingarea">
        <lane id=":17_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.89" width="4.00" shape="786.27,374.88 786.51,376.86 794.80,377.86 796.80,377.86 796.51,376.60 795.63,375.64 794.17,374.99 792.12,374.65 789.49,374.61"/>
    </edge>
    <edge id=":17_w1" function="walkingarea">
        <lane id=":17_w1_0" index="0" allow="pedestrian" speed="2.78" length="15.07" width="4.00" shape="803.20,377.86 805.20,377.86 804.84,374.41 803.76,370.95 801.97,367.48 799.46,363.99 796.23,360.49 792.28,356.98 791.02,358.53 794.74,361.83 797.79,365.10 800.15,368.34 801.85,371.55 802.86,374.72"/>
    </edge>
    <edge id=":17_w2" function="walkingarea">
        <lane id=":17_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="786.97,363.48 785.70,365.03 785.27,366.54 785.50,368.52 787.39,368.16 788.62,367.61 789.20,366.86 789.11,365.93 788.37,364.80"/>
    </edge>
    <edge id=":18_0" function="internal">
        <lane id=":18_0_0" index="0" disallow="pedestrian" speed="7.25" length="8.14" shape="62.67,512.79 60.80,511.76 59.47,510.36 58.67,508.60 58.40,506.48"/>
    </edge>
    <edge id=":18_1" function="internal">
        <lane id=":18_1_0" index="0" disallow="pedestrian" speed="5.47" length="4.31" shape="61.60,506.48 61.74,507.60 62.17,508.53 62.87,509.27 63.86,509.82"/>
    </edge>
    <edge id=":18_c0" function="crossing" crossingEdges="18to19 19to18">
        <lane id=":18_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="62.60,507.59 60.22,513.54" outlineShape="64.46,508.34 62.08,514.28 57.87,514.03 59.34,515.14 61.34,516.14 62.08,514.28 58.37,512.79 60.74,506.85 63.20,506.48 63.23,506.91 63.34,507.29 63.51,507.62 63.76,507.91 64.07,508.15"/>
    </edge>
    <edge id=":18_w0" function="walkingarea">
        <lane id=":18_w0_0" index="0" allow="pedestrian" speed="2.78" length="7.03" width="4.00" shape="56.80,506.48 54.80,506.48 54.98,508.70 55.53,510.68 56.43,512.41 57.71,513.90 59.34,515.14 61.34,516.14 62.08,514.28 60.47,513.48 59.15,512.47 58.12,511.27 57.39,509.87 56.95,508.28"/>
    </edge>
    <edge id=":18_w1" function="walkingarea">
        <lane id=":18_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.77" width="4.00" shape="64.46,508.34 65.20,506.48 63.20,506.48 63.23,506.91 63.34,507.29 63.51,507.62 63.76,507.91 64.07,508.15"/>
    </edge>
    <edge id=":19_0" function="internal">
        <lane id=":19_0_0" index="0" disallow="pedestrian" speed="6.53" length="9.97" shape="230.36,518.68 229.34,515.94 227.80,514.29 225.73,513.71 223.14,514.22"/>
    </edge>
    <edge id=":19_1" function="internal">
        <lane id=":19_1_0" index="0" disallow="pedestrian" speed="7.83" length="15.91" shape="230.36,518.68 229.98,514.18 231.22,510.97 234.07,509.04 238.54,508.40"/>
    </edge>
    <edge id=":19_2" function="internal">
        <lane id=":19_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="230.36,518.68 230.87,517.33 231.56,516.76 232.43,516.97 233.48,517.96"/>
    </edge>
    <edge id=":19_3" function="internal">
        <lane id=":19_3_0" index="0" disallow="pedestrian" speed="6.30" length="9.84" shape="238.54,511.60 235.77,512.00 234.01,513.19 233.24,515.18 233.48,517.96"/>
    </edge>
    <edge id=":19_4" function="internal">
        <lane id=":19_4_0" index="0" disallow="pedestrian" speed="8.00" length="15.76" shape="238.54,511.60 233.87,511.63 230.66,511.90 227.54,512.68 223.14,514.22"/>
    </edge>
    <edge id=":19_5" function="internal">
        <lane id=":19_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="238.54,511.60 237.34,510.80 236.94,510.00 237.34,509.20 238.54,508.40"/>
    </edge>
    <edge id=":19_6" function="internal">
        <lane id=":19_6_0" index="0" disallow="pedestrian" speed="8.00" length="16.89" shape="222.04,511.21 226.75,509.56 230.10,508.73 233.53,508.43 238.54,508.40"/>
    </edge>
    <edge id=":19_7" function="internal">
        <lane id=":19_7_0" index="0" disallow="pedestrian" speed="8.00" length="15.61" shape="222.04,511.21 226.17,510.38 229.46,511.23 231.89,513.76 233.48,517.96"/>
    </edge>
    <edge id=":19_8" function="internal">
        <lane id=":19_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="222.04,511.21 223.44,511.55 224.09,512.17 223.99,513.05 223.14,514.22"/>
    </edge>
    <edge id=":19_c0" function="crossing" crossingEdges="19to25 25to19">
        <lane id=":19_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="234.59,515.65 228.35,517.09" outlineShape="235.04,517.60 228.80,519.04 228.35,517.62 227.74,516.54 226.97,515.82 226.25,515.52 227.90,515.14 234.14,513.70 236.23,513.66 235.40,514.30 234.98,515.15 234.85,516.25"/>
    </edge>
    <edge id=":19_c1" function="crossing" crossingEdges="19to20 20to19">
        <lane id=":19_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="236.54,506.80 236.54,513.20" outlineShape="238.54,506.80 238.54,513.20 237.19,513.32 236.14,513.69 235.40,514.30 234.98,515.15 234.54,513.20 234.54,506.80 234.54,504.81 231.82,504.90 229.46,505.16 227.15,505.67 224.42,506.53 220.80,507.83 221.49,509.71 224.97,508.46 227.60,507.63 229.81,507.14 232.08,506.89 234.84,506.81"/>
    </edge>
    <edge id=":19_c2" function="crossing" crossingEdges="19to18 18to19">
        <lane id=":19_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="225.57,515.03 223.37,509.02" outlineShape="223.69,515.72 221.49,509.71 224.57,506.49 224.42,506.53 220.80,507.83 221.49,509.71 225.24,508.34 227.45,514.34 227.74,516.54 226.97,515.82 226.04,515.44 224.95,515.41"/>
    </edge>
    <edge id=":19_w0" function="walkingarea">
        <lane id=":19_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.61" width="4.00" shape="223.69,515.72 224.38,517.60 226.85,519.49 228.80,519.04 228.35,517.62 227.74,516.54 226.97,515.82 226.04,515.44 224.95,515.41"/>
    </edge>
    <edge id=":19_w1" function="walkingarea">
        <lane id=":19_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.35" width="4.00" shape="235.04,517.60 236.99,517.15 238.54,515.20 238.54,513.20 237.19,513.32 236.14,513.69 235.40,514.30 234.98,515.15 234.85,516.25"/>
    </edge>
    <edge id=":19_w2" function="walkingarea">
        <lane id=":19_w2_0" index="0" allow="pedestrian" speed="2.78" length="11.08" width="4.00" shape="238.54,506.80 238.54,504.80 234.69,504.81 231.82,504.90 229.46,505.16 227.15,505.67 224.42,506.53 220.80,507.83 221.49,509.71 224.97,508.46 227.60,507.63 229.81,507.14 232.08,506.89 234.84,506.81"/>
    </edge>
    <edge id=":2_0" function="internal">
        <lane id=":2_0_0" index="0" disallow="pedestrian" speed="7.74" length="9.36" shape="228.40,67.20 228.14,64.42 227.37,62.20 226.08,60.54 224.28,59.44"/>
    </edge>
    <edge id=":2_1" function="internal">
        <lane id=":2_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="228.40,67.20 228.95,63.35 230.60,60.60 233.35,58.95 237.20,58.40"/>
    </edge>
    <edge id=":2_2" function="internal">
        <lane id=":2_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="228.40,67.20 229.20,66.00 230.00,65.60 230.80,66.00 231.60,67.20"/>
    </edge>
    <edge id=":2_3" function="internal">
        <lane id=":2_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="237.20,61.60 234.75,61.95 233.00,63.00 231.95,64.75 231.60,67.20"/>
    </edge>
    <edge id=":2_4" function="internal">
        <lane id=":2_4_0" index="0" disallow="pedestrian" speed="8.00" length="13.25" shape="237.20,61.60 233.27,61.60 230.56,61.43 227.94,60.80 224.28,59.44"/>
    </edge>
    <edge id=":2_5" function="internal">
        <lane id=":2_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="237.20,61.60 236.00,60.80 235.60,60.00 236.00,59.20 237.20,58.40"/>
    </edge>
    <edge id=":2_6" function="internal">
        <lane id=":2_6_0" index="0" disallow="pedestrian" speed="8.00" length="12.02" shape="225.47,56.46 228.79,57.70 231.17,58.26 233.64,58.41 237.20,58.40"/>
    </edge>
    <edge id=":2_7" function="internal">
        <lane id=":2_7_0" index="0" disallow="pedestrian" speed="8.00" length="13.18" shape="225.47,56.46 228.15,58.05 230.07,60.37 231.22,63.42 231.60,67.20"/>
    </edge>
    <edge id=":2_8" function="internal">
        <lane id=":2_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="225.47,56.46 226.29,57.65 226.36,58.54 225.69,59.14 224.28,59.44"/>
    </edge>
    <edge id=":2_c0" function="crossing" crossingEdges="2to7 7to2">
        <lane id=":2_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="233.20,65.20 226.80,65.20" outlineShape="233.30,67.20 226.70,67.20 226.71,65.63 226.45,64.27 226.05,63.20 237.20,63.20 235.98,63.31 234.98,63.64 234.20,64.20 233.64,64.98 233.31,65.98"/>
    </edge>
    <edge id=":2_c1" function="crossing" crossingEdges="2to3 3to2">
        <lane id=":2_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="235.20,56.80 235.20,63.20" outlineShape="237.20,56.80 237.20,63.20 233.20,67.20 235.20,67.20 237.20,65.20 237.20,63.20 233.20,67.20 233.20,56.80 234.78,56.81"/>
    </edge>
    <edge id=":2_c2" function="crossing" crossingEdges="2to1 1to2">
        <lane id=":2_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="225.54,61.66 227.92,55.72" outlineShape="223.69,60.92 226.06,54.98 228.31,55.84 229.83,56.32 226.52,64.61 226.45,64.27 226.02,63.11 225.42,62.17 224.64,61.44"/>
    </edge>
    <edge id=":2_w0" function="walkingarea">
        <lane id=":2_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.08" width="4.00" shape="223.69,60.92 222.94,62.78 224.80,67.20 226.80,67.20 226.71,65.63 226.45,64.27 226.02,63.11 225.42,62.17 224.64,61.44"/>
    </edge>
    <edge id=":2_w1" function="walkingarea">
        <lane id=":2_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="233.20,67.20 235.20,67.20 237.20,65.20 237.20,63.20 235.98,63.31 234.98,63.64 234.20,64.20 233.64,64.98 233.31,65.98"/>
    </edge>
    <edge id=":2_w2" function="walkingarea">
        <lane id=":2_w2_0" index="0" allow="pedestrian" speed="2.78" length="6.87" width="4.00" shape="237.20,56.80 237.20,54.80 226.81,53.12 226.06,54.98 228.31,55.84 230.02,56.38 231.48,56.68 232.97,56.79 234.78,56.81"/>
    </edge>
    <edge id=":20_0" function="internal">
        <lane id=":20_0_0" index="0" disallow="pedestrian" speed="8.00" length="18.77" shape="384.14,511.60 365.37,511.60"/>
    </edge>
    <edge id=":20_1" function="internal">
        <lane id=":20_1_0" index="0" disallow="pedestrian" speed="8.00" length="19.95" shape="384.14,511.60 378.63,510.86 375.28,508.73 372.44,505.34 368.48,500.84"/>
    </edge>
    <edge id=":20_2" function="internal">
        <lane id=":20_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="384.14,511.60 382.94,510.80 382.54,510.00 382.94,509.20 384.14,508.40"/>
    </edge>
    <edge id=":20_3" function="internal">
        <lane id=":20_3_0" index="0" disallow="pedestrian" speed="8.00" length="17.48" shape="370.73,498.56 374.15,502.57 376.53,505.68 379.37,507.69 384.14,508.40"/>
    </edge>
    <edge id=":20_4" function="internal">
        <lane id=":20_4_0" index="0" disallow="pedestrian" speed="8.00" length="22.90" shape="370.73,498.56 375.33,504.27 375.97,508.34 372.65,510.79 365.37,511.60"/>
    </edge>
    <edge id=":20_5" function="internal">
        <lane id=":20_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="370.73,498.56 371.02,499.98 370.74,500.83 369.90,501.11 368.48,500.84"/>
    </edge>
    <edge id=":20_6" function="internal">
        <lane id=":20_6_0" index="0" disallow="pedestrian" speed="6.26" length="13.29" shape="365.37,508.40 369.59,507.93 371.52,506.51 371.15,504.14 368.48,500.84"/>
    </edge>
    <edge id=":20_7" function="internal">
        <lane id=":20_7_0" index="0" disallow="pedestrian" speed="8.00" length="18.77" shape="365.37,508.40 384.14,508.40"/>
    </edge>
    <edge id=":20_8" function="internal">
        <lane id=":20_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="365.37,508.40 366.57,509.20 366.97,510.00 366.57,510.80 365.37,511.60"/>
    </edge>
    <edge id=":20_c0" function="crossing" crossingEdges="20to22 22to20">
        <lane id=":20_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="382.14,506.80 382.14,513.20" outlineShape="384.14,506.80 384.14,513.20 380.14,513.20 380.14,506.16 380.93,506.48"/>
    </edge>
    <edge id=":20_c1" function="crossing" crossingEdges="20to21 21to20">
        <lane id=":20_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="368.78,503.38 373.28,498.83" outlineShape="367.36,501.97 371.86,497.43 371.93,497.36 374.14,500.01 374.47,500.47 374.70,500.24 370.20,504.79 368.74,506.16 369.29,505.59 369.30,504.65 368.65,503.45"/>
    </edge>
    <edge id=":20_c2" function="crossing" crossingEdges="20to19 19to20">
        <lane id=":20_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="367.37,513.20 367.37,506.80" outlineShape="365.37,513.20 365.37,506.80 367.33,506.67 368.64,506.26 369.29,505.59 369.30,504.80 369.37,506.80 369.37,513.20"/>
    </edge>
    <edge id=":20_w0" function="walkingarea">
        <lane id=":20_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.94" width="4.00" shape="369.37,513.20 365.37,513.20 365.37,515.20 384.14,515.20 384.14,513.20 380.14,513.20"/>
    </edge>
    <edge id=":20_w1" function="walkingarea">
        <lane id=":20_w1_0" index="0" allow="pedestrian" speed="2.78" length="9.65" width="4.00" shape="384.14,506.80 384.14,504.80 373.27,496.01 371.86,497.43 374.14,500.01 375.77,502.27 377.16,504.15 378.74,505.58 380.93,506.48"/>
    </edge>
    <edge id=":20_w2" function="walkingarea">
        <lane id=":20_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.32" width="4.00" shape="367.36,501.97 365.95,503.39 365.37,504.80 365.37,506.80 367.33,506.67 368.64,506.26 369.29,505.59 369.30,504.65 368.65,503.45"/>
    </edge>
    <edge id=":21_0" function="internal">
        <lane id=":21_0_0" index="0" disallow="pedestrian" speed="8.00" length="4.01" shape="266.29,399.54 263.46,396.69"/>
    </edge>
    <edge id=":21_1" function="internal">
        <lane id=":21_1_0" index="0" disallow="pedestrian" speed="8.00" length="3.95" shape="265.76,394.46 268.54,397.27"/>
    </edge>
    <edge id=":21_c0" function="crossing" crossingEdges="21to20 20to21">
        <lane id=":21_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="268.25,394.72 263.74,399.27" outlineShape="269.67,396.13 265.16,400.67 265.09,400.75 262.32,397.80 266.83,393.31 269.74,396.06 271.08,394.71 268.34,391.95 266.95,393.30"/>
    </edge>
    <edge id=":21_w0" function="walkingarea">
        <lane id=":21_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.86" width="4.00" shape="262.32,397.80 260.88,399.20 263.75,402.10 265.16,400.67 262.32,397.86"/>
    </edge>
    <edge id=":21_w1" function="walkingarea">
        <lane id=":21_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.77" width="4.00" shape="266.83,393.31 269.67,396.13 271.08,394.71 268.34,391.95 266.90,393.34"/>
    </edge>
    <edge id=":22_0" function="internal">
        <lane id=":22_0_0" index="0" disallow="pedestrian" speed="8.00" length="9.46" shape="497.49,509.27 495.78,510.43 494.54,512.16 493.78,514.44 493.50,517.29"/>
    </edge>
    <edge id=":22_1" function="internal">
        <lane id=":22_1_0" index="0" disallow="pedestrian" speed="8.00" length="13.15" shape="497.49,509.27 493.92,510.76 491.33,511.44 488.63,511.61 484.73,511.60"/>
    </edge>
    <edge id=":22_2" function="internal">
        <lane id=":22_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="497.49,509.27 496.07,509.03 495.37,508.47 495.41,507.58 496.17,506.35"/>
    </edge>
    <edge id=":22_3" function="internal">
        <lane id=":22_3_0" index="0" disallow="pedestrian" speed="8.00" length="11.78" shape="484.73,508.40 488.22,508.42 490.64,508.28 492.97,507.69 496.17,506.35"/>
    </edge>
    <edge id=":22_4" function="internal">
        <lane id=":22_4_0" index="0" disallow="pedestrian" speed="7.99" length="14.29" shape="484.73,508.40 488.61,508.96 491.37,510.62 493.00,513.40 493.50,517.29"/>
    </edge>
    <edge id=":22_5" function="internal">
        <lane id=":22_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="484.73,508.40 485.93,509.20 486.33,510.00 485.93,510.80 484.73,511.60"/>
    </edge>
    <edge id=":22_6" function="internal">
        <lane id=":22_6_0" index="0" disallow="pedestrian" speed="6.49" length="9.08" shape="490.30,517.25 489.98,514.78 488.95,513.01 487.20,511.95 484.73,511.60"/>
    </edge>
    <edge id=":22_7" function="internal">
        <lane id=":22_7_0" index="0" disallow="pedestrian" speed="8.00" length="13.09" shape="490.30,517.25 490.71,513.46 491.83,510.38 493.64,508.01 496.17,506.35"/>
    </edge>
    <edge id=":22_8" function="internal">
        <lane id=":22_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="490.30,517.25 491.12,516.06 491.92,515.67 492.72,516.08 493.50,517.29"/>
    </edge>
    <edge id=":22_c0" function="crossing" crossingEdges="22to23 23to22">
        <lane id=":22_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="493.69,505.72 496.33,511.55" outlineShape="495.51,504.90 498.15,510.72 497.24,511.28 496.49,512.06 495.90,513.05 495.47,514.25 495.44,514.43 491.79,506.37 493.36,505.82"/>
    </edge>
    <edge id=":22_c1" function="crossing" crossingEdges="22to20 20to22">
        <lane id=":22_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="486.73,513.20 486.73,506.80" outlineShape="484.73,513.20 484.73,506.80 487.08,506.82 488.73,506.81 488.73,513.20 488.39,515.31 488.29,514.99 487.74,514.21 486.96,513.65 485.96,513.31"/>
    </edge>
    <edge id=":22_c2" function="crossing" crossingEdges="22to26 26to22">
        <lane id=":22_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="495.13,515.31 488.73,515.23" outlineShape="495.10,517.31 488.70,517.23 488.61,516.00 488.29,514.99 487.74,514.21 486.96,513.65 486.64,513.54 488.76,513.23 495.16,513.31 495.80,513.32 495.47,514.25 495.21,515.67"/>
    </edge>
    <edge id=":22_w0" function="walkingarea">
        <lane id=":22_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.24" width="4.00" shape="495.10,517.31 497.10,517.34 498.98,512.55 498.15,510.72 497.24,511.28 496.49,512.06 495.90,513.05 495.47,514.25 495.21,515.67"/>
    </edge>
    <edge id=":22_w1" function="walkingarea">
        <lane id=":22_w1_0" index="0" allow="pedestrian" speed="2.78" length="6.64" width="4.00" shape="495.51,504.90 494.68,503.07 484.73,504.80 484.73,506.80 487.08,506.82 488.85,506.81 490.30,506.70 491.72,506.39 493.36,505.82"/>
    </edge>
    <edge id=":22_w2" function="walkingarea">
        <lane id=":22_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="484.73,513.20 484.73,515.20 486.70,517.20 488.70,517.23 488.61,516.00 488.29,514.99 487.74,514.21 486.96,513.65 485.96,513.31"/>
    </edge>
    <edge id=":23_0" function="internal">
        <lane id=":23_0_0" index="0" disallow="pedestrian" speed="8.00" length="7.61" shape="645.06,445.30 643.44,444.75 641.68,444.64 639.76,444.95 637.70,445.71"/>
    </edge>
    <edge id=":23_1" function="internal">
        <lane id=":23_1_0" index="0" disallow="pedestrian" speed="8.00" length="10.46" shape="645.06,445.30 643.03,443.93 641.44,442.07 640.29,439.72 639.59,436.86"/>
    </edge>
    <edge id=":23_2" function="internal">
        <lane id=":23_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="645.06,445.30 644.34,444.05 644.34,443.15 645.05,442.61 646.48,442.43"/>
    </edge>
    <edge id=":23_3" function="internal">
        <lane id=":23_3_0" index="0" disallow="pedestrian" speed="7.91" length="7.38" shape="642.75,436.38 643.25,438.46 644.04,440.17 645.11,441.49 646.48,442.43"/>
    </edge>
    <edge id=":23_4" function="internal">
        <lane id=":23_4_0" index="0" disallow="pedestrian" speed="8.00" length="11.50" shape="642.75,436.38 642.82,439.43 642.00,442.00 640.29,444.09 637.70,445.71"/>
    </edge>
    <edge id=":23_5" function="internal">
        <lane id=":23_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="642.75,436.38 642.15,437.68 641.42,438.20 640.56,437.93 639.59,436.86"/>
    </edge>
    <edge id=":23_6" function="internal">
        <lane id=":23_6_0" index="0" disallow="pedestrian" speed="6.57" length="7.31" shape="636.38,442.79 638.03,441.77 639.11,440.44 639.63,438.80 639.59,436.86"/>
    </edge>
    <edge id=":23_7" function="internal">
        <lane id=":23_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.44" shape="636.38,442.79 639.13,441.81 641.73,441.42 644.18,441.63 646.48,442.43"/>
    </edge>
    <edge id=":23_8" function="internal">
        <lane id=":23_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="636.38,442.79 637.80,443.02 638.50,443.59 638.46,444.48 637.70,445.71"/>
    </edge>
    <edge id=":23_c0" function="crossing" crossingEdges="23to24 24to23">
        <lane id=":23_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="645.39,440.11 642.56,445.85" outlineShape="647.19,440.99 644.35,446.73 644.31,446.82 644.35,446.73 643.52,446.41 642.62,446.25 641.65,446.24 640.62,446.39 639.97,446.57 644.57,437.27 644.91,438.33 645.34,439.22 645.86,439.95 646.48,440.54"/>
    </edge>
    <edge id=":23_c1" function="crossing" crossingEdges="23to16 16to23">
        <lane id=":23_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="638.31,439.08 644.64,438.11" outlineShape="638.01,437.11 644.33,436.13 644.57,437.31 644.91,438.33 645.34,439.22 645.85,439.95 644.94,440.09 638.62,441.06 636.41,440.95 636.55,440.87 637.20,440.31 637.67,439.65 637.96,438.90 638.07,438.05"/>
    </edge>
    <edge id=":23_c2" function="crossing" crossingEdges="23to22 22to23">
        <lane id=":23_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="640.18,446.34 637.54,440.51" outlineShape="638.36,447.16 635.72,441.33 636.55,440.87 637.20,440.31 637.67,439.65 637.96,438.90 638.07,438.05 638.06,437.89 639.36,439.68 642.01,445.51 642.34,446.25 641.65,446.24 640.62,446.39 639.52,446.70"/>
    </edge>
    <edge id=":23_w0" function="walkingarea">
        <lane id=":23_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.40" width="4.00" shape="638.36,447.16 639.19,448.98 643.47,448.52 644.35,446.73 643.52,446.41 642.62,446.25 641.65,446.24 640.62,446.39 639.52,446.70"/>
    </edge>
    <edge id=":23_w1" function="walkingarea">
        <lane id=":23_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.17" width="4.00" shape="647.19,440.99 648.07,439.20 646.31,435.83 644.33,436.13 644.57,437.31 644.91,438.33 645.34,439.22 645.86,439.95 646.48,440.54"/>
    </edge>
    <edge id=":23_w2" function="walkingarea">
        <lane id=":23_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.71" width="4.00" shape="638.01,437.11 636.03,437.41 634.89,439.51 635.72,441.33 636.55,440.87 637.20,440.31 637.67,439.65 637.96,438.90 638.07,438.05"/>
    </edge>
    <edge id=":24_0" function="internal">
        <lane id=":24_0_0" index="0" disallow="pedestrian" speed="8.00" length="19.93" shape="801.60,509.63 801.50,515.50 800.80,519.59 798.88,523.22 795.15,527.66"/>
    </edge>
    <edge id=":24_1" function="internal">
        <lane id=":24_1_0" index="0" disallow="pedestrian" speed="7.79" length="18.07" shape="801.60,509.63 800.87,514.94 798.70,517.91 795.07,518.54 790.00,516.85"/>
    </edge>
    <edge id=":24_2" function="internal">
        <lane id=":24_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="801.60,509.63 800.80,510.83 800.00,511.23 799.20,510.83 798.40,509.63"/>
    </edge>
    <edge id=":24_3" function="internal">
        <lane id=":24_3_0" index="0" disallow="pedestrian" speed="6.18" length="10.88" shape="791.41,513.98 794.47,515.00 796.65,514.62 797.96,512.83 798.40,509.63"/>
    </edge>
    <edge id=":24_4" function="internal">
        <lane id=":24_4_0" index="0" disallow="pedestrian" speed="8.00" length="17.47" shape="791.41,513.98 795.85,516.91 797.95,520.16 797.72,523.75 795.15,527.66"/>
    </edge>
    <edge id=":24_5" function="internal">
        <lane id=":24_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="791.41,513.98 792.13,515.23 792.14,516.12 791.43,516.66 790.00,516.85"/>
    </edge>
    <edge id=":24_6" function="internal">
        <lane id=":24_6_0" index="0" disallow="pedestrian" speed="6.55" length="11.16" shape="792.79,525.50 794.33,523.08 794.39,520.83 792.94,518.75 790.00,516.85"/>
    </edge>
    <edge id=":24_7" function="internal">
        <lane id=":24_7_0" index="0" disallow="pedestrian" speed="8.00" length="17.52" shape="792.79,525.50 796.06,521.59 797.73,518.40 798.32,514.79 798.40,509.63"/>
    </edge>
    <edge id=":24_8" function="internal">
        <lane id=":24_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="792.79,525.50 794.19,525.16 795.05,525.40 795.37,526.24 795.15,527.66"/>
    </edge>
    <edge id=":24_c0" function="crossing" crossingEdges="24to17 17to24">
        <lane id=":24_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="796.80,511.63 803.20,511.63" outlineShape="796.80,509.63 803.20,509.63 805.13,513.63 805.20,509.63 803.20,509.63 803.20,513.63 796.80,513.63 794.72,513.25 795.63,512.97 796.28,512.28 796.67,511.16"/>
    </edge>
    <edge id=":24_c1" function="crossing" crossingEdges="24to23 23to24">
        <lane id=":24_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="791.08,519.17 793.91,513.43" outlineShape="789.29,518.28 792.12,512.54 793.55,513.10 794.72,513.25 795.63,512.97 796.28,512.28 795.71,514.31 792.87,520.05 792.45,520.92 791.98,520.16 790.87,519.20"/>
    </edge>
    <edge id=":24_c2" function="crossing" crossingEdges="24to27 27to24">
        <lane id=":24_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="797.68,527.27 792.96,522.95" outlineShape="796.32,528.75 791.61,524.42 792.42,523.29 792.75,522.21 792.60,521.17 792.20,520.52 794.31,521.47 799.03,525.80"/>
    </edge>
    <edge id=":24_w0" function="walkingarea">
        <lane id=":24_w0_0" index="0" allow="pedestrian" speed="2.78" length="13.29" width="4.00" shape="796.32,528.75 797.80,530.10 800.69,526.72 802.72,523.74 804.03,520.85 804.78,517.75 805.12,514.11 805.20,509.63 803.20,509.63 803.17,514.06 802.94,517.44 802.34,520.19 801.16,522.72 799.22,525.44"/>
    </edge>
    <edge id=":24_w1" function="walkingarea">
        <lane id=":24_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.36" width="4.00" shape="796.80,509.63 794.80,509.63 793.01,510.75 792.12,512.54 793.55,513.10 794.72,513.25 795.63,512.97 796.28,512.28 796.67,511.16"/>
    </edge>
    <edge id=":24_w2" function="walkingarea">
        <lane id=":24_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.98" width="4.00" shape="789.29,518.28 788.40,520.07 790.13,523.07 791.61,524.42 792.42,523.29 792.75,522.21 792.60,521.17 791.98,520.16 790.87,519.20"/>
    </edge>
    <edge id=":25_0" function="internal">
        <lane id=":25_0_0" index="0" disallow="pedestrian" speed="7.40" length="6.97" shape="262.26,642.44 260.62,641.68 259.33,640.61 258.39,639.22 257.79,637.52"/>
    </edge>
    <edge id=":25_1" function="internal">
        <lane id=":25_1_0" index="0" disallow="pedestrian" speed="5.57" length="3.69" shape="260.90,636.80 261.22,637.70 261.72,638.43 262.41,639.00 263.27,639.40"/>
    </edge>
    <edge id=":25_c0" function="crossing" crossingEdges="25to26 26to25">
        <lane id=":25_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="261.88,637.25 259.86,643.33" outlineShape="263.78,637.89 261.75,643.96 257.56,643.89 257.90,644.20 259.40,645.13 261.12,645.86 261.75,643.96 257.96,642.69 259.98,636.62 262.46,636.44 262.57,636.78 262.72,637.09 262.92,637.35 263.16,637.57 263.45,637.75"/>
    </edge>
    <edge id=":25_w0" function="walkingarea">
        <lane id=":25_w0_0" index="0" allow="pedestrian" speed="2.78" length="6.13" width="4.00" shape="256.23,637.88 254.28,638.33 254.83,640.12 255.62,641.69 256.64,643.05 257.90,644.20 259.40,645.13 261.12,645.86 261.75,643.96 260.36,643.38 259.15,642.62 258.14,641.69 257.31,640.59 256.67,639.32"/>
    </edge>
    <edge id=":25_w1" function="walkingarea">
        <lane id=":25_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.70" width="4.00" shape="263.78,637.89 264.41,635.99 262.46,636.44 262.57,636.78 262.72,637.09 262.92,637.35 263.16,637.57 263.45,637.75"/>
    </edge>
    <edge id=":26_0" function="internal">
        <lane id=":26_0_0" index="0" disallow="pedestrian" speed="8.00" length="14.10" shape="497.94,660.81 483.96,662.59"/>
    </edge>
    <edge id=":26_1" function="internal">
        <lane id=":26_1_0" index="0" disallow="pedestrian" speed="7.90" length="15.01" shape="497.94,660.81 493.77,660.63 490.80,659.13 489.05,656.30 488.50,652.16"/>
    </edge>
    <edge id=":26_2" function="internal">
        <lane id=":26_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="497.94,660.81 496.67,660.14 496.19,659.38 496.51,658.54 497.63,657.63"/>
    </edge>
    <edge id=":26_3" function="internal">
        <lane id=":26_3_0" index="0" disallow="pedestrian" speed="6.39" length="9.42" shape="491.70,652.20 492.04,654.80 493.14,656.57 495.00,657.52 497.63,657.63"/>
    </edge>
    <edge id=":26_4" function="internal">
        <lane id=":26_4_0" index="0" disallow="pedestrian" speed="8.00" length="14.26" shape="491.70,652.20 491.17,656.29 489.71,659.38 487.30,661.48 483.96,662.59"/>
    </edge>
    <edge id=":26_5" function="internal">
        <lane id=":26_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="491.70,652.20 490.89,653.39 490.08,653.78 489.29,653.37 488.50,652.16"/>
    </edge>
    <edge id=":26_6" function="internal">
        <lane id=":26_6_0" index="0" disallow="pedestrian" speed="7.17" length="9.73" shape="483.45,659.43 485.63,658.67 487.20,657.21 488.16,655.04 488.50,652.16"/>
    </edge>
    <edge id=":26_7" function="internal">
        <lane id=":26_7_0" index="0" disallow="pedestrian" speed="8.00" length="14.29" shape="483.45,659.43 497.63,657.63"/>
    </edge>
    <edge id=":26_8" function="internal">
        <lane id=":26_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="483.45,659.43 484.76,660.03 485.29,660.75 485.02,661.61 483.96,662.59"/>
    </edge>
    <edge id=":26_c0" function="crossing" crossingEdges="26to27 27to26">
        <lane id=":26_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="495.48,656.24 496.11,662.60" outlineShape="497.47,656.04 498.10,662.41 494.12,662.80 493.49,656.44 497.47,656.04 497.27,654.05 495.30,652.25 493.30,652.22 493.40,653.50 493.67,654.32"/>
    </edge>
    <edge id=":26_c1" function="crossing" crossingEdges="26to22 22to26">
        <lane id=":26_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="486.88,654.13 493.28,654.22" outlineShape="486.90,652.13 493.30,652.22 493.40,653.50 493.74,654.53 494.32,655.29 495.13,655.80 495.34,655.85 493.25,656.22 486.85,656.13 485.95,656.12 486.46,655.05 486.78,653.72"/>
    </edge>
    <edge id=":26_c2" function="crossing" crossingEdges="26to25 25to26">
        <lane id=":26_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="486.19,663.85 485.17,657.53" outlineShape="484.21,664.17 483.20,657.85 484.31,657.53 485.23,656.95 485.94,656.13 486.46,655.05 486.67,654.20 488.16,663.53 484.23,664.27 484.53,666.14 498.30,664.40 498.10,662.41 494.12,662.80 488.16,663.53"/>
    </edge>
    <edge id=":26_w0" function="walkingarea">
        <lane id=":26_w0_0" index="0" allow="pedestrian" speed="2.78" length="8.74" width="4.00" shape="488.16,663.53 484.21,664.17 484.53,666.14 498.30,664.40 498.10,662.41 494.12,662.80"/>
    </edge>
    <edge id=":26_w1" function="walkingarea">
        <lane id=":26_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.33" width="4.00" shape="497.47,656.04 497.27,654.05 495.30,652.25 493.30,652.22 493.40,653.50 493.74,654.53 494.32,655.29 495.13,655.80 496.18,656.05"/>
    </edge>
    <edge id=":26_w2" function="walkingarea">
        <lane id=":26_w2_0" index="0" allow="pedestrian" speed="2.78" length="4.00" width="4.00" shape="486.90,652.13 484.90,652.11 482.88,655.87 483.20,657.85 484.31,657.53 485.23,656.95 485.94,656.13 486.46,655.05 486.78,653.72"/>
    </edge>
    <edge id=":27_0" function="internal">
        <lane id=":27_0_0" index="0" disallow="pedestrian" speed="7.98" length="5.04" shape="692.52,639.62 691.49,640.68 690.64,641.28 689.65,641.60 688.18,641.79"/>
    </edge>
    <edge id=":27_1" function="internal">
        <lane id=":27_1_0" index="0" disallow="pedestrian" speed="5.98" length="2.67" shape="687.87,638.61 688.64,638.50 689.17,638.34 689.62,638.02 690.16,637.46"/>
    </edge>
    <edge id=":27_c0" function="crossing" crossingEdges="27to24 24to27">
        <lane id=":27_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="687.63,637.85 692.35,642.17" outlineShape="688.98,636.37 693.70,640.70 692.11,644.67 692.30,644.60 693.16,644.04 694.07,643.22 695.17,642.05 693.77,640.77 691.00,643.65 686.28,639.32 687.71,637.01 688.01,636.98 688.25,636.93 688.43,636.86 688.60,636.76 688.77,636.60"/>
    </edge>
    <edge id=":27_w0" function="walkingarea">
        <lane id=":27_w0_0" index="0" allow="pedestrian" speed="2.78" length="4.47" width="4.00" shape="688.34,643.38 688.54,645.37 690.14,645.19 691.35,644.95 692.30,644.60 693.16,644.04 694.07,643.22 695.17,642.05 693.70,640.70 692.81,641.64 692.07,642.31 691.38,642.76 690.61,643.04 689.63,643.23"/>
    </edge>
    <edge id=":27_w1" function="walkingarea">
        <lane id=":27_w1_0" index="0" allow="pedestrian" speed="2.78" length="1.59" width="4.00" shape="688.98,636.37 687.51,635.02 687.71,637.01 688.01,636.98 688.25,636.93 688.43,636.86 688.60,636.76 688.77,636.60"/>
    </edge>
    <edge id=":3_0" function="internal">
        <lane id=":3_0_0" index="0" disallow="pedestrian" speed="8.00" length="4.00" shape="402.00,61.60 398.00,61.60"/>
    </edge>
    <edge id=":3_1" function="internal">
        <lane id=":3_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.00" shape="398.00,58.40 402.00,58.40"/>
    </edge>
    <edge id=":3_c0" function="crossing" crossingEdges="3to4 4to3">
        <lane id=":3_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="400.00,56.80 400.00,63.20" outlineShape="402.00,56.80 402.00,63.20 398.00,64.20 398.00,65.20 402.00,65.20 402.00,63.20 398.00,63.20 398.00,56.80"/>
    </edge>
    <edge id=":3_w0" function="walkingarea">
        <lane id=":3_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="398.00,63.20 398.00,65.20 402.00,65.20 402.00,63.20 398.00,63.20"/>
    </edge>
    <edge id=":3_w1" function="walkingarea">
        <lane id=":3_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="398.00,56.80 402.00,56.80 402.00,54.80 398.00,54.80 398.00,56.80"/>
    </edge>
    <edge id=":4_0" function="internal">
        <lane id=":4_0_0" index="0" disallow="pedestrian" speed="8.00" length="4.00" shape="592.00,61.60 588.00,61.60"/>
    </edge>
    <edge id=":4_1" function="internal">
        <lane id=":4_1_0" index="0" disallow="pedestrian" speed="8.00" length="4.00" shape="588.00,58.40 592.00,58.40"/>
    </edge>
    <edge id=":4_c0" function="crossing" crossingEdges="4to5 5to4">
        <lane id=":4_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="590.00,56.80 590.00,63.20" outlineShape="592.00,56.80 592.00,63.20 588.00,64.20 588.00,65.20 592.00,65.20 592.00,63.20 588.00,63.20 588.00,56.80"/>
    </edge>
    <edge id=":4_w0" function="walkingarea">
        <lane id=":4_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="588.00,63.20 588.00,65.20 592.00,65.20 592.00,63.20 588.00,63.20"/>
    </edge>
    <edge id=":4_w1" function="walkingarea">
        <lane id=":4_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.82" width="4.00" shape="588.00,56.80 592.00,56.80 592.00,54.80 588.00,54.80 588.00,56.80"/>
    </edge>
    <edge id=":5_0" function="internal">
        <lane id=":5_0_0" index="0" disallow="pedestrian" speed="7.54" length="19.62" shape="788.05,58.40 794.22,59.11 797.11,61.26 796.71,64.83 793.02,69.84"/>
    </edge>
    <edge id=":5_1" function="internal">
        <lane id=":5_1_0" index="0" disallow="pedestrian" speed="5.67" length="2.30" shape="790.68,67.65 792.05,65.80"/>
    </edge>
    <edge id=":5_2" function="internal">
        <lane id=":5_2_0" index="0" disallow="pedestrian" speed="5.67" length="8.08" shape="792.05,65.80 792.63,65.01 792.84,63.11 791.31,61.98 788.05,61.60"/>
    </edge>
    <edge id=":5_c0" function="crossing" crossingEdges="5to4 4to5">
        <lane id=":5_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="790.05,63.20 790.05,56.80" outlineShape="788.05,63.20 788.05,56.80 792.05,56.64 791.12,55.77 788.05,54.80 788.05,56.80 792.05,56.80 792.05,63.20 790.74,64.69 790.71,64.04 790.25,63.57 789.36,63.29"/>
    </edge>
    <edge id=":5_w0" function="walkingarea">
        <lane id=":5_w0_0" index="0" allow="pedestrian" speed="2.78" length="11.69" width="4.00" shape="794.19,70.93 795.66,72.29 797.04,69.38 797.02,65.69 795.86,61.80 793.81,58.30 791.12,55.77 788.05,54.80 788.05,56.80 790.53,57.59 792.70,59.63 794.36,62.45 795.30,65.59 795.31,68.58"/>
    </edge>
    <edge id=":5_w1" function="walkingarea">
        <lane id=":5_w1_0" index="0" allow="pedestrian" speed="2.78" length="2.35" width="4.00" shape="788.05,63.20 788.05,65.20 789.51,66.56 790.34,65.54 790.74,64.69 790.71,64.04 790.25,63.57 789.36,63.29"/>
    </edge>
    <edge id=":6_0" function="internal">
        <lane id=":6_0_0" index="0" disallow="pedestrian" speed="8.00" length="14.40" shape="58.40,217.20 58.40,202.80"/>
    </edge>
    <edge id=":6_1" function="internal">
        <lane id=":6_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="58.40,217.20 58.95,213.35 60.60,210.60 63.35,208.95 67.20,208.40"/>
    </edge>
    <edge id=":6_2" function="internal">
        <lane id=":6_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="58.40,217.20 59.20,216.00 60.00,215.60 60.80,216.00 61.60,217.20"/>
    </edge>
    <edge id=":6_3" function="internal">
        <lane id=":6_3_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="67.20,211.60 64.75,211.95 63.00,213.00 61.95,214.75 61.60,217.20"/>
    </edge>
    <edge id=":6_4" function="internal">
        <lane id=":6_4_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="67.20,211.60 63.35,211.05 60.60,209.40 58.95,206.65 58.40,202.80"/>
    </edge>
    <edge id=":6_5" function="internal">
        <lane id=":6_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="67.20,211.60 66.00,210.80 65.60,210.00 66.00,209.20 67.20,208.40"/>
    </edge>
    <edge id=":6_6" function="internal">
        <lane id=":6_6_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="61.60,202.80 61.95,205.25 63.00,207.00 64.75,208.05 67.20,208.40"/>
    </edge>
    <edge id=":6_7" function="internal">
        <lane id=":6_7_0" index="0" disallow="pedestrian" speed="8.00" length="14.40" shape="61.60,202.80 61.60,217.20"/>
    </edge>
    <edge id=":6_8" function="internal">
        <lane id=":6_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="61.60,202.80 60.80,204.00 60.00,204.40 59.20,204.00 58.40,202.80"/>
    </edge>
    <edge id=":6_c0" function="crossing" crossingEdges="6to12 12to6">
        <lane id=":6_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="63.20,215.20 56.80,215.20" outlineShape="63.20,217.20 56.80,217.20 56.80,213.20 67.20,213.20 65.98,213.31 64.98,213.64 64.20,214.20 63.64,214.98 63.31,215.98"/>
    </edge>
    <edge id=":6_c1" function="crossing" crossingEdges="6to7 7to6">
        <lane id=":6_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="65.20,206.80 65.20,213.20" outlineShape="67.20,206.70 67.20,213.30 63.20,217.20 65.20,217.20 67.20,215.20 67.20,213.20 63.20,217.20 63.20,202.80 63.31,204.02 63.64,205.02 64.20,205.80 64.98,206.36 65.98,206.69"/>
    </edge>
    <edge id=":6_c2" function="crossing" crossingEdges="6to1 1to6">
        <lane id=":6_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="56.80,204.80 63.20,204.80" outlineShape="56.80,202.80 63.20,202.80 67.20,206.80 67.20,204.80 65.20,202.80 63.20,202.80 67.20,206.80 56.80,206.80"/>
    </edge>
    <edge id=":6_w0" function="walkingarea">
        <lane id=":6_w0_0" index="0" allow="pedestrian" speed="2.78" length="9.03" width="4.00" shape="56.80,206.80 56.80,202.80 54.80,202.80 54.80,217.20 56.80,217.20 56.80,213.20"/>
    </edge>
    <edge id=":6_w1" function="walkingarea">
        <lane id=":6_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="63.20,217.20 65.20,217.20 67.20,215.20 67.20,213.20 65.98,213.31 64.98,213.64 64.20,214.20 63.64,214.98 63.31,215.98"/>
    </edge>
    <edge id=":6_w2" function="walkingarea">
        <lane id=":6_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="67.20,206.80 67.20,204.80 65.20,202.80 63.20,202.80 63.31,204.02 63.64,205.02 64.20,205.80 64.98,206.36 65.98,206.69"/>
    </edge>
    <edge id=":7_0" function="internal">
        <lane id=":7_0_0" index="0" disallow="pedestrian" speed="6.51" length="9.03" shape="228.40,217.20 228.05,214.75 227.00,213.00 225.25,211.95 222.80,211.60"/>
    </edge>
    <edge id=":7_1" function="internal">
        <lane id=":7_1_0" index="0" disallow="pedestrian" speed="8.00" length="14.71" shape="228.40,217.20 228.40,202.49"/>
    </edge>
    <edge id=":7_2" function="internal">
        <lane id=":7_2_0" index="0" disallow="pedestrian" speed="8.00" length="14.53" shape="228.40,217.20 228.96,213.36 230.65,210.54 233.47,208.74 237.41,207.96"/>
    </edge>
    <edge id=":7_3" function="internal">
        <lane id=":7_3_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="228.40,217.20 229.20,216.00 230.00,215.60 230.80,216.00 231.60,217.20"/>
    </edge>
    <edge id=":7_4" function="internal">
        <lane id=":7_4_0" index="0" disallow="pedestrian" speed="6.82" length="9.59" shape="237.60,211.16 234.97,211.67 233.10,212.84 231.97,214.69 231.60,217.20"/>
    </edge>
    <edge id=":7_5" function="internal">
        <lane id=":7_5_0" index="0" disallow="pedestrian" speed="8.00" length="14.80" shape="237.60,211.16 222.80,211.60"/>
    </edge>
    <edge id=":7_6" function="internal">
        <lane id=":7_6_0" index="0" disallow="pedestrian" speed="7.95" length="14.61" shape="237.60,211.16 233.57,210.82 230.70,209.26 228.97,206.48 228.40,202.49"/>
    </edge>
    <edge id=":7_7" function="internal">
        <lane id=":7_7_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="237.60,211.16 236.35,210.43 235.90,209.65 236.26,208.83 237.41,207.96"/>
    </edge>
    <edge id=":7_8" function="internal">
        <lane id=":7_8_0" index="0" disallow="pedestrian" speed="6.44" length="9.23" shape="231.60,202.49 231.96,205.01 233.05,206.76 234.87,207.75 237.41,207.96"/>
    </edge>
    <edge id=":7_9" function="internal">
        <lane id=":7_9_0" index="0" disallow="pedestrian" speed="8.00" length="14.71" shape="231.60,202.49 231.60,217.20"/>
    </edge>
    <edge id=":7_10" function="internal">
        <lane id=":7_10_0" index="0" disallow="pedestrian" speed="8.00" length="14.45" shape="231.60,202.49 231.05,206.47 229.40,209.32 226.65,211.03 222.80,211.60"/>
    </edge>
    <edge id=":7_11" function="internal">
        <lane id=":7_11_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="231.60,202.49 230.80,203.69 230.00,204.09 229.20,203.69 228.40,202.49"/>
    </edge>
    <edge id=":7_12" function="internal">
        <lane id=":7_12_0" index="0" disallow="pedestrian" speed="6.59" length="9.29" shape="222.80,208.40 225.25,208.03 227.00,206.92 228.05,205.07 228.40,202.49"/>
    </edge>
    <edge id=":7_13" function="internal">
        <lane id=":7_13_0" index="0" disallow="pedestrian" speed="8.00" length="14.61" shape="222.80,208.40 237.41,207.96"/>
    </edge>
    <edge id=":7_14" function="internal">
        <lane id=":7_14_0" index="0" disallow="pedestrian" speed="8.00" length="14.19" shape="222.80,208.40 226.65,208.95 229.40,210.60 231.05,213.35 231.60,217.20"/>
    </edge>
    <edge id=":7_15" function="internal">
        <lane id=":7_15_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="222.80,208.40 224.00,209.20 224.40,210.00 224.00,210.80 222.80,211.60"/>
    </edge>
    <edge id=":7_c0" function="crossing" crossingEdges="7to13 13to7">
        <lane id=":7_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="233.20,215.20 226.80,215.20" outlineShape="233.30,217.20 226.70,217.20 222.80,213.20 222.80,215.20 224.80,217.20 226.80,217.20 222.80,213.20 235.64,213.20 235.20,213.36 234.32,214.00 233.70,214.85 233.32,215.91"/>
    </edge>
    <edge id=":7_c1" function="crossing" crossingEdges="7to8 8to7">
        <lane id=":7_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="235.32,206.48 235.69,212.87" outlineShape="237.31,206.36 237.69,212.75 236.32,212.95 235.20,213.36 234.32,214.00 233.80,214.71 233.70,212.99 233.32,206.60 233.57,204.48 233.66,204.75 234.23,205.52 235.03,206.04 236.06,206.32"/>
    </edge>
    <edge id=":7_c2" function="crossing" crossingEdges="7to2 2to7">
        <lane id=":7_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="226.80,204.49 233.20,204.49" outlineShape="226.70,202.49 233.30,202.49 233.31,203.74 233.66,204.75 234.23,205.52 235.03,206.04 235.30,206.12 233.20,206.49 226.80,206.49 224.77,206.41 225.02,206.32 225.80,205.72 226.36,204.88 226.69,203.80"/>
    </edge>
    <edge id=":7_c3" function="crossing" crossingEdges="7to6 6to7">
        <lane id=":7_c3_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="224.80,213.20 224.80,206.80" outlineShape="222.80,213.30 222.80,206.70 224.02,206.68 225.02,206.32 225.80,205.72 226.36,204.88 226.42,204.68 226.80,206.80 226.80,213.20 226.47,215.31 226.36,214.98 225.80,214.20 225.02,213.64 224.02,213.31"/>
    </edge>
    <edge id=":7_w0" function="walkingarea">
        <lane id=":7_w0_0" index="0" allow="pedestrian" speed="2.78" length="3.30" width="4.00" shape="222.80,213.20 222.80,215.20 224.80,217.20 226.80,217.20 226.69,215.98 226.36,214.98 225.80,214.20 225.02,213.64 224.02,213.31"/>
    </edge>
    <edge id=":7_w1" function="walkingarea">
        <lane id=":7_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.70" width="4.00" shape="233.20,217.20 235.20,217.20 237.81,214.75 237.69,212.75 236.32,212.95 235.20,213.36 234.32,214.00 233.70,214.85 233.32,215.91"/>
    </edge>
    <edge id=":7_w2" function="walkingarea">
        <lane id=":7_w2_0" index="0" allow="pedestrian" speed="2.78" length="3.31" width="4.00" shape="237.31,206.36 237.20,204.37 235.20,202.49 233.20,202.49 233.31,203.74 233.66,204.75 234.23,205.52 235.03,206.04 236.06,206.32"/>
    </edge>
    <edge id=":7_w3" function="walkingarea">
        <lane id=":7_w3_0" index="0" allow="pedestrian" speed="2.78" length="3.44" width="4.00" shape="226.80,202.49 224.80,202.49 222.80,204.80 222.80,206.80 224.02,206.68 225.02,206.32 225.80,205.72 226.36,204.88 226.69,203.80"/>
    </edge>
    <edge id=":8_0" function="internal">
        <lane id=":8_0_0" index="0" disallow="pedestrian" speed="5.97" length="2.68" shape="400.56,202.50 399.93,202.02 399.44,201.78 398.89,201.69 398.10,201.71"/>
    </edge>
    <edge id=":8_1" function="internal">
        <lane id=":8_1_0" index="0" disallow="pedestrian" speed="7.97" length="5.07" shape="397.91,198.52 399.40,198.48 400.43,198.63 401.37,199.10 402.56,200.00"/>
    </edge>
    <edge id=":8_c0" function="crossing" crossingEdges="8to9 9to8">
        <lane id=":8_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="402.00,197.50 398.00,202.50" outlineShape="403.56,198.75 399.56,203.75 398.19,203.31 398.31,205.31 399.50,203.82 396.44,201.25 400.44,196.25 399.92,196.89 400.12,196.90 400.93,197.06 401.69,197.40 402.53,197.95"/>
    </edge>
    <edge id=":8_w0" function="walkingarea">
        <lane id=":8_w0_0" index="0" allow="pedestrian" speed="2.78" length="1.59" width="4.00" shape="398.19,203.31 398.31,205.31 399.56,203.75 399.31,203.56 399.12,203.43 398.94,203.35 398.74,203.31 398.50,203.30"/>
    </edge>
    <edge id=":8_w1" function="walkingarea">
        <lane id=":8_w1_0" index="0" allow="pedestrian" speed="2.78" length="4.50" width="4.00" shape="403.56,198.75 404.81,197.19 403.53,196.20 402.50,195.52 401.56,195.10 400.55,194.90 399.32,194.86 397.70,194.93 397.82,196.92 399.12,196.87 400.12,196.90 400.93,197.06 401.69,197.40 402.53,197.95"/>
    </edge>
    <edge id=":9_0" function="internal">
        <lane id=":9_0_0" index="0" disallow="pedestrian" speed="7.01" length="7.00" shape="444.95,232.89 443.25,233.37 441.86,234.27 440.78,235.58 440.02,237.30"/>
    </edge>
    <edge id=":9_1" function="internal">
        <lane id=":9_1_0" index="0" disallow="pedestrian" speed="8.00" length="10.58" shape="444.95,232.89 442.30,233.01 439.77,232.59 437.36,231.61 435.05,230.09"/>
    </edge>
    <edge id=":9_2" function="internal">
        <lane id=":9_2_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="444.95,232.89 443.65,232.27 443.13,231.54 443.41,230.69 444.49,229.72"/>
    </edge>
    <edge id=":9_3" function="internal">
        <lane id=":9_3_0" index="0" disallow="pedestrian" speed="8.00" length="7.95" shape="437.05,227.59 438.79,228.75 440.61,229.49 442.51,229.81 444.49,229.72"/>
    </edge>
    <edge id=":9_4" function="internal">
        <lane id=":9_4_0" index="0" disallow="pedestrian" speed="8.00" length="10.85" shape="437.05,227.59 439.04,229.64 440.19,231.94 440.52,234.49 440.02,237.30"/>
    </edge>
    <edge id=":9_5" function="internal">
        <lane id=":9_5_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="437.05,227.59 437.49,228.97 437.30,229.84 436.49,230.22 435.05,230.09"/>
    </edge>
    <edge id=":9_6" function="internal">
        <lane id=":9_6_0" index="0" disallow="pedestrian" speed="6.74" length="6.99" shape="436.97,236.35 437.29,234.54 437.08,232.89 436.33,231.41 435.05,230.09"/>
    </edge>
    <edge id=":9_7" function="internal">
        <lane id=":9_7_0" index="0" disallow="pedestrian" speed="8.00" length="10.61" shape="436.97,236.35 438.11,233.76 439.75,231.80 441.87,230.45 444.49,229.72"/>
    </edge>
    <edge id=":9_8" function="internal">
        <lane id=":9_8_0" index="0" disallow="pedestrian" speed="3.65" length="4.67" shape="436.97,236.35 438.09,235.44 438.97,235.30 439.61,235.92 440.02,237.30"/>
    </edge>
    <edge id=":9_c0" function="crossing" crossingEdges="9to10 10to9">
        <lane id=":9_c0_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="442.27,228.43 443.20,234.76" outlineShape="444.25,228.14 445.18,234.47 444.32,234.68 443.57,235.02 442.91,235.50 442.35,236.12 441.90,236.88 441.60,237.64 440.13,227.60 441.03,227.94 442.08,228.16 443.15,228.23"/>
    </edge>
    <edge id=":9_c1" function="crossing" crossingEdges="9to8 8to9">
        <lane id=":9_c1_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="435.62,232.59 439.61,227.59" outlineShape="434.05,231.34 438.05,226.34 438.12,226.27 439.02,227.03 440.01,227.56 441.03,227.94 441.77,228.10 441.18,228.84 437.18,233.84 435.56,235.32 435.64,234.98 435.66,234.15 435.52,233.37 435.20,232.64 434.72,231.97"/>
    </edge>
    <edge id=":9_c2" function="crossing" crossingEdges="9to14 14to9">
        <lane id=":9_c2_0" index="0" allow="pedestrian" speed="2.78" length="6.40" width="4.00" shape="442.14,235.87 436.03,233.96" outlineShape="441.55,237.78 435.44,235.87 435.64,234.98 435.66,234.15 435.52,233.37 435.20,232.64 434.72,231.97 434.46,231.73 436.63,232.05 442.74,233.96 444.66,234.60 444.32,234.68 443.57,235.02 442.91,235.50 442.35,236.12 441.90,236.88"/>
    </edge>
    <edge id=":9_w0" function="walkingarea">
        <lane id=":9_w0_0" index="0" allow="pedestrian" speed="2.78" length="2.74" width="4.00" shape="441.55,237.78 443.46,238.37 445.47,236.45 445.18,234.47 444.32,234.68 443.57,235.02 442.91,235.50 442.35,236.12 441.90,236.88"/>
    </edge>
    <edge id=":9_w1" function="walkingarea">
        <lane id=":9_w1_0" index="0" allow="pedestrian" speed="2.78" length="3.67" width="4.00" shape="444.25,228.14 443.96,226.16 439.30,224.78 438.05,226.34 439.02,227.03 440.01,227.56 441.03,227.94 442.08,228.16 443.15,228.23"/>
    </edge>
    <edge id=":9_w2" function="walkingarea">
        <lane id=":9_w2_0" index="0" allow="pedestrian" speed="2.78" length="2.65" width="4.00" shape="434.05,231.34 432.81,232.90 433.53,235.27 435.44,235.87 435.64,234.98 435.66,234.15 435.52,233.37 435.20,232.64 434.72,231.97"/>
    </edge>

    <edge id="10to11" from="10" to="11" priority="-1">
        <lane id="10to11_0" index="0" allow="pedestrian" speed="8.00" length="35.83" width="2.00" shape="601.57,211.71 632.76,229.34"/>
        <lane id="10to11_1" index="1" disallow="pedestrian" speed="8.00" length="35.83" shape="600.29,213.98 631.48,231.61"/>
    </edge>
    <edge id="10to15" from="10" to="15" priority="-1">
        <lane id="10to15_0" index="0" allow="pedestrian" speed="8.00" length="131.89" width="2.00" shape="594.20,220.91 594.20,352.80"/>
        <lane id="10to15_1" index="1" disallow="pedestrian" speed="8.00" length="131.89" shape="591.60,220.91 591.60,352.80"/>
    </edge>
    <edge id="10to9" from="10" to="9" priority="-1">
        <lane id="10to9_0" index="0" allow="pedestrian" speed="8.00" length="138.82" width="2.00" shape="582.68,215.32 445.33,235.46"/>
        <lane id="10to9_1" index="1" disallow="pedestrian" speed="8.00" length="138.82" shape="582.30,212.75 444.95,232.89"/>
    </edge>
    <edge id="11to10" from="11" to="10" priority="-1">
        <lane id="11to10_0" index="0" allow="pedestrian" speed="8.00" length="35.83" width="2.00" shape="628.62,236.66 597.43,219.03"/>
        <lane id="11to10_1" index="1" disallow="pedestrian" speed="8.00" length="35.83" shape="629.90,234.39 598.71,216.76"/>
    </edge>
    <edge id="11to17" from="11" to="17" priority="-1">
        <lane id="11to17_0" index="0" allow="pedestrian" speed="8.00" length="190.02" width="2.00" shape="644.50,237.52 791.65,357.75"/>
        <lane id="11to17_1" index="1" disallow="pedestrian" speed="8.00" length="190.02" shape="642.86,239.54 790.00,359.77"/>
    </edge>
    <edge id="11to5" from="11" to="5" priority="-1">
        <lane id="11to5_0" index="0" allow="pedestrian" speed="8.00" length="221.06" width="2.00" shape="638.07,227.61 788.78,65.88"/>
        <lane id="11to5_1" index="1" disallow="pedestrian" speed="8.00" length="221.06" shape="639.98,229.39 790.68,67.65"/>
    </edge>
    <edge id="12to13" from="12" to="13" priority="-1">
        <lane id="12to13_0" index="0" allow="pedestrian" speed="8.00" length="155.60" width="2.00" shape="67.20,355.80 222.80,355.80"/>
        <lane id="12to13_1" index="1" disallow="pedestrian" speed="8.00" length="155.60" shape="67.20,358.40 222.80,358.40"/>
    </edge>
    <edge id="12to18" from="12" to="18" priority="-1">
        <lane id="12to18_0" index="0" allow="pedestrian" speed="8.00" length="139.28" width="2.00" shape="64.20,367.20 64.20,506.48"/>
        <lane id="12to18_1" index="1" disallow="pedestrian" speed="8.00" length="139.28" shape="61.60,367.20 61.60,506.48"/>
    </edge>
    <edge id="12to6" from="12" to="6" priority="-1">
        <lane id="12to6_0" index="0" allow="pedestrian" speed="8.00" length="135.60" width="2.00" shape="55.80,352.80 55.80,217.20"/>
        <lane id="12to6_1" index="1" disallow="pedestrian" speed="8.00" length="135.60" shape="58.40,352.80 58.40,217.20"/>
    </edge>
    <edge id="13to12" from="13" to="12" priority="-1">
        <lane id="13to12_0" index="0" allow="pedestrian" speed="8.00" length="155.60" width="2.00" shape="222.80,364.20 67.20,364.20"/>
        <lane id="13to12_1" index="1" disallow="pedestrian" speed="8.00" length="155.60" shape="222.80,361.60 67.20,361.60"/>
    </edge>
    <edge id="13to14" from="13" to="14" priority="-1">
        <lane id="13to14_0" index="0" allow="pedestrian" speed="8.00" length="149.86" width="2.00" shape="244.31,355.80 394.18,355.80"/>
        <lane id="13to14_1" index="1" disallow="pedestrian" speed="8.00" length="149.86" shape="244.31,358.40 394.18,358.40"/>
    </edge>
    <edge id="13to21" from="13" to="21" priority="-1">
        <lane id="13to21_0" index="0" allow="pedestrian" speed="8.00" length="35.32" width="2.00" shape="242.99,367.33 267.62,392.64"/>
        <lane id="13to21_1" index="1" disallow="pedestrian" speed="8.00" length="35.32" shape="241.13,369.14 265.76,394.46"/>
    </edge>
    <edge id="13to7" from="13" to="7" priority="-1">
        <lane id="13to7_0" index="0" allow="pedestrian" speed="8.00" length="135.60" width="2.00" shape="225.80,352.80 225.80,217.20"/>
        <lane id="13to7_1" index="1" disallow="pedestrian" speed="8.00" length="135.60" shape="228.40,352.80 228.40,217.20"/>
    </edge>
    <edge id="14to13" from="14" to="13" priority="-1">
        <lane id="14to13_0" index="0" allow="pedestrian" speed="8.00" length="149.86" width="2.00" shape="394.18,364.20 244.31,364.20"/>
        <lane id="14to13_1" index="1" disallow="pedestrian" speed="8.00" length="149.86" shape="394.18,361.60 244.31,361.60"/>
    </edge>
    <edge id="14to15" from="14" to="15" priority="-1">
        <lane id="14to15_0" index="0" allow="pedestrian" speed="8.00" length="173.73" width="2.00" shape="409.07,355.80 582.80,355.80"/>
        <lane id="14to15_1" index="1" disallow="pedestrian" speed="8.00" length="173.73" shape="409.07,358.40 582.80,358.40"/>
    </edge>
    <edge id="14to9" from="14" to="9" priority="-1">
        <lane id="14to9_0" index="0" allow="pedestrian" speed="8.00" length="119.98" width="2.00" shape="398.70,350.09 434.48,235.57"/>
        <lane id="14to9_1" index="1" disallow="pedestrian" speed="8.00" length="119.98" shape="401.18,350.86 436.97,236.35"/>
    </edge>
    <edge id="15to10" from="15" to="10" priority="-1">
        <lane id="15to10_0" index="0" allow="pedestrian" speed="8.00" length="131.89" width="2.00" shape="585.80,352.80 585.80,220.91"/>
        <lane id="15to10_1" index="1" disallow="pedestrian" speed="8.00" length="131.89" shape="588.40,352.80 588.40,220.91"/>
    </edge>
    <edge id="15to14" from="15" to="14" priority="-1">
        <lane id="15to14_0" index="0" allow="pedestrian" speed="8.00" length="173.73" width="2.00" shape="582.80,364.20 409.07,364.20"/>
        <lane id="15to14_1" index="1" disallow="pedestrian" speed="8.00" length="173.73" shape="582.80,361.60 409.07,361.60"/>
    </edge>
    <edge id="15to16" from="15" to="16" priority="-1">
        <lane id="15to16_0" index="0" allow="pedestrian" speed="8.00" length="44.25" width="2.00" shape="596.29,359.20 632.85,384.13"/>
        <lane id="15to16_1" index="1" disallow="pedestrian" speed="8.00" length="44.25" shape="594.82,361.35 631.38,386.28"/>
    </edge>
    <edge id="16to15" from="16" to="15" priority="-1">
        <lane id="16to15_0" index="0" allow="pedestrian" speed="8.00" length="44.25" width="2.00" shape="628.11,391.07 591.56,366.14"/>
        <lane id="16to15_1" index="1" disallow="pedestrian" speed="8.00" length="44.25" shape="629.58,388.92 593.02,364.00"/>
    </edge>
    <edge id="16to17" from="16" to="17" priority="-1">
        <lane id="16to17_0" index="0" allow="pedestrian" speed="8.00" length="145.61" width="2.00" shape="640.82,384.95 785.39,367.53"/>
        <lane id="16to17_1" index="1" disallow="pedestrian" speed="8.00" length="145.61" shape="641.13,387.53 785.70,370.11"/>
    </edge>
    <edge id="16to23" from="16" to="23" priority="-1">
        <lane id="16to23_0" index="0" allow="pedestrian" speed="8.00" length="39.79" width="2.00" shape="639.27,396.65 645.32,435.98"/>
        <lane id="16to23_1" index="1" disallow="pedestrian" speed="8.00" length="39.79" shape="636.70,397.04 642.75,436.38"/>
    </edge>
    <edge id="17to11" from="17" to="11" priority="-1">
        <lane id="17to11_0" index="0" allow="pedestrian" speed="8.00" length="190.02" width="2.00" shape="786.34,364.26 639.19,244.03"/>
        <lane id="17to11_1" index="1" disallow="pedestrian" speed="8.00" length="190.02" shape="787.98,362.25 640.83,242.02"/>
    </edge>
    <edge id="17to16" from="17" to="16" priority="-1">
        <lane id="17to16_0" index="0" allow="pedestrian" speed="8.00" length="145.61" width="2.00" shape="786.39,375.87 641.82,393.29"/>
        <lane id="17to16_1" index="1" disallow="pedestrian" speed="8.00" length="145.61" shape="786.08,373.29 641.51,390.71"/>
    </edge>
    <edge id="17to24" from="17" to="24" priority="-1">
        <lane id="17to24_0" index="0" allow="pedestrian" speed="8.00" length="131.77" width="2.00" shape="804.20,377.86 804.20,509.63"/>
        <lane id="17to24_1" index="1" disallow="pedestrian" speed="8.00" length="131.77" shape="801.60,377.86 801.60,509.63"/>
    </edge>
    <edge id="18to12" from="18" to="12" priority="-1">
        <lane id="18to12_0" index="0" allow="pedestrian" speed="8.00" length="139.28" width="2.00" shape="55.80,506.48 55.80,367.20"/>
        <lane id="18to12_1" index="1" disallow="pedestrian" speed="8.00" length="139.28" shape="58.40,506.48 58.40,367.20"/>
    </edge>
    <edge id="18to19" from="18" to="19" priority="-1" shape="60.00,510.00 110.00,530.00 170.00,532.00 230.00,510.00">
        <lane id="18to19_0" index="0" allow="pedestrian" speed="8.00" length="164.23" width="2.00" shape="64.83,507.41 110.88,525.83 169.32,527.78 221.14,508.77"/>
        <lane id="18to19_1" index="1" disallow="pedestrian" speed="8.00" length="164.23" shape="63.86,509.82 110.33,528.41 169.74,530.39 222.04,511.21"/>
    </edge>
    <edge id="19to18" from="19" to="18" priority="-1" shape="230.00,510.00 170.00,532.00 110.00,530.00 60.00,510.00">
        <lane id="19to18_0" index="0" allow="pedestrian" speed="8.00" length="168.53" width="2.00" shape="224.04,516.66 170.68,536.22 109.12,534.17 61.71,515.21"/>
        <lane id="19to18_1" index="1" disallow="pedestrian" speed="8.00" length="168.53" shape="223.14,514.22 170.26,533.61 109.67,531.59 62.67,512.79"/>
    </edge>
    <edge id="19to20" from="19" to="20" priority="-1">
        <lane id="19to20_0" index="0" allow="pedestrian" speed="8.00" length="126.83" width="2.00" shape="238.54,505.80 365.37,505.80"/>
        <lane id="19to20_1" index="1" disallow="pedestrian" speed="8.00" length="126.83" shape="238.54,508.40 365.37,508.40"/>
    </edge>
    <edge id="19to25" from="19" to="25" priority="-1">
        <lane id="19to25_0" index="0" allow="pedestrian" speed="8.00" length="121.96" width="2.00" shape="236.01,517.37 263.44,636.21"/>
        <lane id="19to25_1" index="1" disallow="pedestrian" speed="8.00" length="121.96" shape="233.48,517.96 260.90,636.80"/>
    </edge>
    <edge id="1to2" from="1" to="2" priority="-1" shape="60.00,60.00 110.00,40.00 175.00,38.00 230.00,60.00">
        <lane id="1to2_0" index="0" allow="pedestrian" speed="8.00" length="171.31" width="2.00" shape="61.71,54.79 109.13,35.82 175.75,33.78 226.43,54.05"/>
        <lane id="1to2_1" index="1" disallow="pedestrian" speed="8.00" length="171.31" shape="62.67,57.21 109.67,38.41 175.28,36.39 225.47,56.46"/>
    </edge>
    <edge id="1to6" from="1" to="6" priority="-1">
        <lane id="1to6_0" index="0" allow="pedestrian" speed="8.00" length="139.28" width="2.00" shape="64.20,63.52 64.20,202.80"/>
        <lane id="1to6_1" index="1" disallow="pedestrian" speed="8.00" length="139.28" shape="61.60,63.52 61.60,202.80"/>
    </edge>
    <edge id="20to19" from="20" to="19" priority="-1">
        <lane id="20to19_0" index="0" allow="pedestrian" speed="8.00" length="126.83" width="2.00" shape="365.37,514.20 238.54,514.20"/>
        <lane id="20to19_1" index="1" disallow="pedestrian" speed="8.00" length="126.83" shape="365.37,511.60 238.54,511.60"/>
    </edge>
    <edge id="20to21" from="20" to="21" priority="-1">
        <lane id="20to21_0" index="0" allow="pedestrian" speed="8.00" length="143.89" width="2.00" shape="366.65,502.68 264.46,401.39"/>
        <lane id="20to21_1" index="1" disallow="pedestrian" speed="8.00" length="143.89" shape="368.48,500.84 266.29,399.54"/>
    </edge>
    <edge id="20to22" from="20" to="22" priority="-1">
        <lane id="20to22_0" index="0" allow="pedestrian" speed="8.00" length="100.59" width="2.00" shape="384.14,505.80 484.73,505.80"/>
        <lane id="20to22_1" index="1" disallow="pedestrian" speed="8.00" length="100.59" shape="384.14,508.40 484.73,508.40"/>
    </edge>
    <edge id="21to13" from="21" to="13" priority="-1">
        <lane id="21to13_0" index="0" allow="pedestrian" speed="8.00" length="35.32" width="2.00" shape="261.60,398.50 236.97,373.19"/>
        <lane id="21to13_1" index="1" disallow="pedestrian" speed="8.00" length="35.32" shape="263.46,396.69 238.84,371.38"/>
    </edge>
    <edge id="21to20" from="21" to="20" priority="-1">
        <lane id="21to20_0" index="0" allow="pedestrian" speed="8.00" length="143.89" width="2.00" shape="270.37,395.42 372.56,496.72"/>
        <lane id="21to20_1" index="1" disallow="pedestrian" speed="8.00" length="143.89" shape="268.54,397.27 370.73,498.56"/>
    </edge>
    <edge id="22to20" from="22" to="20" priority="-1">
        <lane id="22to20_0" index="0" allow="pedestrian" speed="8.00" length="100.59" width="2.00" shape="484.73,514.20 384.14,514.20"/>
        <lane id="22to20_1" index="1" disallow="pedestrian" speed="8.00" length="100.59" shape="484.73,511.60 384.14,511.60"/>
    </edge>
    <edge id="22to23" from="22" to="23" priority="-1">
        <lane id="22to23_0" index="0" allow="pedestrian" speed="8.00" length="153.95" width="2.00" shape="495.10,503.99 635.31,440.42"/>
        <lane id="22to23_1" index="1" disallow="pedestrian" speed="8.00" length="153.95" shape="496.17,506.35 636.38,442.79"/>
    </edge>
    <edge id="22to26" from="22" to="26" priority="-1">
        <lane id="22to26_0" index="0" allow="pedestrian" speed="8.00" length="134.92" width="2.00" shape="496.10,517.33 494.30,652.23"/>
        <lane id="22to26_1" index="1" disallow="pedestrian" speed="8.00" length="134.92" shape="493.50,517.29 491.70,652.20"/>
    </edge>
    <edge id="23to16" from="23" to="16" priority="-1">
        <lane id="23to16_0" index="0" allow="pedestrian" speed="8.00" length="39.79" width="2.00" shape="637.02,437.26 630.97,397.93"/>
        <lane id="23to16_1" index="1" disallow="pedestrian" speed="8.00" length="39.79" shape="639.59,436.86 633.54,397.53"/>
    </edge>
    <edge id="23to22" from="23" to="22" priority="-1">
        <lane id="23to22_0" index="0" allow="pedestrian" speed="8.00" length="153.95" width="2.00" shape="638.78,448.07 498.56,511.64"/>
        <lane id="23to22_1" index="1" disallow="pedestrian" speed="8.00" length="153.95" shape="637.70,445.71 497.49,509.27"/>
    </edge>
    <edge id="23to24" from="23" to="24" priority="-1">
        <lane id="23to24_0" index="0" allow="pedestrian" speed="8.00" length="161.63" width="2.00" shape="647.63,440.10 792.56,511.65"/>
        <lane id="23to24_1" index="1" disallow="pedestrian" speed="8.00" length="161.63" shape="646.48,442.43 791.41,513.98"/>
    </edge>
    <edge id="24to17" from="24" to="17" priority="-1">
        <lane id="24to17_0" index="0" allow="pedestrian" speed="8.00" length="131.77" width="2.00" shape="795.80,509.63 795.80,377.86"/>
        <lane id="24to17_1" index="1" disallow="pedestrian" speed="8.00" length="131.77" shape="798.40,509.63 798.40,377.86"/>
    </edge>
    <edge id="24to23" from="24" to="23" priority="-1">
        <lane id="24to23_0" index="0" allow="pedestrian" speed="8.00" length="161.63" width="2.00" shape="788.85,519.18 643.91,447.63"/>
        <lane id="24to23_1" index="1" disallow="pedestrian" speed="8.00" length="161.63" shape="790.00,516.85 645.06,445.30"/>
    </edge>
    <edge id="24to27" from="24" to="27" priority="-1">
        <lane id="24to27_0" index="0" allow="pedestrian" speed="8.00" length="151.87" width="2.00" shape="797.06,529.42 694.44,641.38"/>
        <lane id="24to27_1" index="1" disallow="pedestrian" speed="8.00" length="151.87" shape="795.15,527.66 692.52,639.62"/>
    </edge>
    <edge id="25to19" from="25" to="19" priority="-1">
        <lane id="25to19_0" index="0" allow="pedestrian" speed="8.00" length="121.96" width="2.00" shape="255.25,638.10 227.83,519.26"/>
        <lane id="25to19_1" index="1" disallow="pedestrian" speed="8.00" length="121.96" shape="257.79,637.52 230.36,518.68"/>
    </edge>
    <edge id="25to26" from="25" to="26" priority="-1" shape="260.00,640.00 320.00,660.00 380.00,668.00 440.00,668.00 490.00,660.00">
        <lane id="25to26_0" index="0" allow="pedestrian" speed="8.00" length="223.73" width="2.00" shape="264.09,636.94 320.95,655.89 380.28,663.80 439.67,663.80 483.04,656.86"/>
        <lane id="25to26_1" index="1" disallow="pedestrian" speed="8.00" length="223.73" shape="263.27,639.40 320.36,658.43 380.11,666.40 439.87,666.40 483.45,659.43"/>
    </edge>
    <edge id="26to22" from="26" to="22" priority="-1">
        <lane id="26to22_0" index="0" allow="pedestrian" speed="8.00" length="134.92" width="2.00" shape="485.90,652.12 487.70,517.21"/>
        <lane id="26to22_1" index="1" disallow="pedestrian" speed="8.00" length="134.92" shape="488.50,652.16 490.30,517.25"/>
    </edge>
    <edge id="26to25" from="26" to="25" priority="-1" shape="490.00,660.00 440.00,668.00 380.00,668.00 320.00,660.00 260.00,640.00">
        <lane id="26to25_0" index="0" allow="pedestrian" speed="8.00" length="226.52" width="2.00" shape="484.37,665.15 440.33,672.20 379.72,672.20 319.05,664.11 261.44,644.91"/>
        <lane id="26to25_1" index="1" disallow="pedestrian" speed="8.00" length="226.52" shape="483.96,662.59 440.13,669.60 379.89,669.60 319.64,661.57 262.26,642.44"/>
    </edge>
    <edge id="26to27" from="26" to="27" priority="-1">
        <lane id="26to27_0" index="0" allow="pedestrian" speed="8.00" length="191.19" width="2.00" shape="497.37,655.04 687.61,636.02"/>
        <lane id="26to27_1" index="1" disallow="pedestrian" speed="8.00" length="191.19" shape="497.63,657.63 687.87,638.61"/>
    </edge>
    <edge id="27to24" from="27" to="24" priority="-1">
        <lane id="27to24_0" index="0" allow="pedestrian" speed="8.00" length="151.87" width="2.00" shape="688.24,635.70 790.87,523.74"/>
        <lane id="27to24_1" index="1" disallow="pedestrian" speed="8.00" length="151.87" shape="690.16,637.46 792.79,525.50"/>
    </edge>
    <edge id="27to26" from="27" to="26" priority="-1">
        <lane id="27to26_0" index="0" allow="pedestrian" speed="8.00" length="191.19" width="2.00" shape="688.44,644.38 498.20,663.40"/>
        <lane id="27to26_1" index="1" disallow="pedestrian" speed="8.00" length="191.19" shape="688.18,641.79 497.94,660.81"/>
    </edge>
    <edge id="2to1" from="2" to="1" priority="-1" shape="230.00,60.00 175.00,38.00 110.00,40.00 60.00,60.00">
        <lane id="2to1_0" index="0" allow="pedestrian" speed="8.00" length="166.84" width="2.00" shape="223.31,61.85 174.25,42.22 110.87,44.18 64.83,62.59"/>
        <lane id="2to1_1" index="1" disallow="pedestrian" speed="8.00" length="166.84" shape="224.28,59.44 174.72,39.61 110.33,41.59 63.86,60.18"/>
    </edge>
    <edge id="2to3" from="2" to="3" priority="-1">
        <lane id="2to3_0" index="0" allow="pedestrian" speed="8.00" length="160.80" width="2.00" shape="237.20,55.80 398.00,55.80"/>
        <lane id="2to3_1" index="1" disallow="pedestrian" speed="8.00" length="160.80" shape="237.20,58.40 398.00,58.40"/>
    </edge>
    <edge id="2to7" from="2" to="7" priority="-1">
        <lane id="2to7_0" index="0" allow="pedestrian" speed="8.00" length="135.29" width="2.00" shape="234.20,67.20 234.20,202.49"/>
        <lane id="2to7_1" index="1" disallow="pedestrian" speed="8.00" length="135.29" shape="231.60,67.20 231.60,202.49"/>
    </edge>
    <edge id="3to2" from="3" to="2" priority="-1">
        <lane id="3to2_0" index="0" allow="pedestrian" speed="8.00" length="160.80" width="2.00" shape="398.00,64.20 237.20,64.20"/>
        <lane id="3to2_1" index="1" disallow="pedestrian" speed="8.00" length="160.80" shape="398.00,61.60 237.20,61.60"/>
    </edge>
    <edge id="3to4" from="3" to="4" priority="-1">
        <lane id="3to4_0" index="0" allow="pedestrian" speed="8.00" length="186.00" width="2.00" shape="402.00,55.80 588.00,55.80"/>
        <lane id="3to4_1" index="1" disallow="pedestrian" speed="8.00" length="186.00" shape="402.00,58.40 588.00,58.40"/>
    </edge>
    <edge id="4to3" from="4" to="3" priority="-1">
        <lane id="4to3_0" index="0" allow="pedestrian" speed="8.00" length="186.00" width="2.00" shape="588.00,64.20 402.00,64.20"/>
        <lane id="4to3_1" index="1" disallow="pedestrian" speed="8.00" length="186.00" shape="588.00,61.60 402.00,61.60"/>
    </edge>
    <edge id="4to5" from="4" to="5" priority="-1">
        <lane id="4to5_0" index="0" allow="pedestrian" speed="8.00" length="196.05" width="2.00" shape="592.00,55.80 788.05,55.80"/>
        <lane id="4to5_1" index="1" disallow="pedestrian" speed="8.00" length="196.05" shape="592.00,58.40 788.05,58.40"/>
    </edge>
    <edge id="5to11" from="5" to="11" priority="-1">
        <lane id="5to11_0" index="0" allow="pedestrian" speed="8.00" length="221.06" width="2.00" shape="794.92,71.61 644.22,233.34"/>
        <lane id="5to11_1" index="1" disallow="pedestrian" speed="8.00" length="221.06" shape="793.02,69.84 642.32,231.57"/>
    </edge>
    <edge id="5to4" from="5" to="4" priority="-1">
        <lane id="5to4_0" index="0" allow="pedestrian" speed="8.00" length="196.05" width="2.00" shape="788.05,64.20 592.00,64.20"/>
        <lane id="5to4_1" index="1" disallow="pedestrian" speed="8.00" length="196.05" shape="788.05,61.60 592.00,61.60"/>
    </edge>
    <edge id="6to1" from="6" to="1" priority="-1">
        <lane id="6to1_0" index="0" allow="pedestrian" speed="8.00" length="139.28" width="2.00" shape="55.80,202.80 55.80,63.52"/>
        <lane id="6to1_1" index="1" disallow="pedestrian" speed="8.00" length="139.28" shape="58.40,202.80 58.40,63.52"/>
    </edge>
    <edge id="6to12" from="6" to="12" priority="-1">
        <lane id="6to12_0" index="0" allow="pedestrian" speed="8.00" length="135.60" width="2.00" shape="64.20,217.20 64.20,352.80"/>
        <lane id="6to12_1" index="1" disallow="pedestrian" speed="8.00" length="135.60" shape="61.60,217.20 61.60,352.80"/>
    </edge>
    <edge id="6to7" from="6" to="7" priority="-1">
        <lane id="6to7_0" index="0" allow="pedestrian" speed="8.00" length="155.60" width="2.00" shape="67.20,205.80 222.80,205.80"/>
        <lane id="6to7_1" index="1" disallow="pedestrian" speed="8.00" length="155.60" shape="67.20,208.40 222.80,208.40"/>
    </edge>
    <edge id="7to13" from="7" to="13" priority="-1">
        <lane id="7to13_0" index="0" allow="pedestrian" speed="8.00" length="135.60" width="2.00" shape="234.20,217.20 234.20,352.80"/>
        <lane id="7to13_1" index="1" disallow="pedestrian" speed="8.00" length="135.60" shape="231.60,217.20 231.60,352.80"/>
    </edge>
    <edge id="7to2" from="7" to="2" priority="-1">
        <lane id="7to2_0" index="0" allow="pedestrian" speed="8.00" length="135.29" width="2.00" shape="225.80,202.49 225.80,67.20"/>
        <lane id="7to2_1" index="1" disallow="pedestrian" speed="8.00" length="135.29" shape="228.40,202.49 228.40,67.20"/>
    </edge>
    <edge id="7to6" from="7" to="6" priority="-1">
        <lane id="7to6_0" index="0" allow="pedestrian" speed="8.00" length="155.60" width="2.00" shape="222.80,214.20 67.20,214.20"/>
        <lane id="7to6_1" index="1" disallow="pedestrian" speed="8.00" length="155.60" shape="222.80,211.60 67.20,211.60"/>
    </edge>
    <edge id="7to8" from="7" to="8" priority="-1">
        <lane id="7to8_0" index="0" allow="pedestrian" speed="8.00" length="160.78" width="2.00" shape="237.26,205.37 397.76,195.92"/>
        <lane id="7to8_1" index="1" disallow="pedestrian" speed="8.00" length="160.78" shape="237.41,207.96 397.91,198.52"/>
    </edge>
    <edge id="8to7" from="8" to="7" priority="-1">
        <lane id="8to7_0" index="0" allow="pedestrian" speed="8.00" length="160.78" width="2.00" shape="398.25,204.31 237.75,213.75"/>
        <lane id="8to7_1" index="1" disallow="pedestrian" speed="8.00" length="160.78" shape="398.10,201.71 237.60,211.16"/>
    </edge>
    <edge id="8to9" from="8" to="9" priority="-1">
        <lane id="8to9_0" index="0" allow="pedestrian" speed="8.00" length="44.17" width="2.00" shape="404.18,197.97 438.68,225.56"/>
        <lane id="8to9_1" index="1" disallow="pedestrian" speed="8.00" length="44.17" shape="402.56,200.00 437.05,227.59"/>
    </edge>
    <edge id="9to10" from="9" to="10" priority="-1">
        <lane id="9to10_0" index="0" allow="pedestrian" speed="8.00" length="138.82" width="2.00" shape="444.11,227.15 581.46,207.01"/>
        <lane id="9to10_1" index="1" disallow="pedestrian" speed="8.00" length="138.82" shape="444.49,229.72 581.83,209.58"/>
    </edge>
    <edge id="9to14" from="9" to="14" priority="-1">
        <lane id="9to14_0" index="0" allow="pedestrian" speed="8.00" length="119.98" width="2.00" shape="442.50,238.08 406.72,352.59"/>
        <lane id="9to14_1" index="1" disallow="pedestrian" speed="8.00" length="119.98" shape="440.02,237.30 404.23,351.82"/>
    </edge>
    <edge id="9to8" from="9" to="8" priority="-1">
        <lane id="9to8_0" index="0" allow="pedestrian" speed="8.00" length="44.17" width="2.00" shape="433.43,232.12 398.94,204.53"/>
        <lane id="9to8_1" index="1" disallow="pedestrian" speed="8.00" length="44.17" shape="435.05,230.09 400.56,202.50"/>
    </edge>

    <junction id="1" type="priority" x="60.00" y="60.00" incLanes="6to1_0 6to1_1 2to1_0 2to1_1 :1_w1_0" intLanes=":1_0_0 :1_1_0 :1_c0_0" shape="54.80,63.52 65.20,63.52 61.34,53.86 59.34,54.86 57.71,56.10 56.43,57.59 55.53,59.32 54.98,61.30">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="10" type="right_before_left" x="590.00" y="210.00" incLanes="15to10_0 15to10_1 11to10_0 11to10_1 9to10_0 9to10_1 :10_w1_0 :10_w2_0 :10_w0_0" intLanes=":10_0_0 :10_1_0 :10_2_0 :10_3_0 :10_4_0 :10_5_0 :10_6_0 :10_7_0 :10_8_0 :10_c0_0 :10_c1_0 :10_c2_0" shape="584.80,220.91 595.20,220.91 595.39,219.91 595.64,219.66 595.97,219.57 596.41,219.65 596.94,219.90 602.06,210.84 598.03,208.56 594.90,206.92 592.16,205.89 589.31,205.42 585.86,205.48 581.31,206.02 582.82,216.31 583.92,216.69 584.31,217.31 584.58,218.23 584.75,219.42">
        <request index="0"  response="100000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="001000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="000000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="000000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000000111" foes="000010001111" cont="0"/>
        <request index="10" response="000001111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111010000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="11" type="right_before_left" x="636.00" y="236.00" incLanes="17to11_0 17to11_1 5to11_0 5to11_1 10to11_0 10to11_1 :11_w1_0 :11_w2_0 :11_w0_0" intLanes=":11_0_0 :11_1_0 :11_2_0 :11_3_0 :11_4_0 :11_5_0 :11_6_0 :11_7_0 :11_8_0 :11_c0_0 :11_c1_0 :11_c2_0" shape="638.56,244.80 645.14,236.75 644.43,235.88 644.32,235.44 644.37,234.97 644.58,234.50 644.95,234.02 637.34,226.93 635.84,228.22 635.14,228.58 634.48,228.74 633.85,228.70 633.25,228.47 628.13,237.53 630.48,238.87 632.20,239.91 633.57,240.83 634.90,241.82 636.46,243.09">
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
    <junction id="12" type="right_before_left" x="60.00" y="360.00" incLanes="18to12_0 18to12_1 13to12_0 13to12_1 6to12_0 6to12_1 :12_w1_0 :12_w2_0 :12_w0_0" intLanes=":12_0_0 :12_1_0 :12_2_0 :12_3_0 :12_4_0 :12_5_0 :12_6_0 :12_7_0 :12_8_0 :12_c0_0 :12_c1_0 :12_c2_0" shape="54.80,367.20 65.20,367.20 65.42,366.09 65.70,365.70 66.09,365.42 66.59,365.26 67.20,365.20 67.20,354.80 66.09,354.58 65.70,354.30 65.42,353.91 65.26,353.41 65.20,352.80 54.80,352.80">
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
    <junction id="13" type="right_before_left" x="230.00" y="360.00" incLanes="21to13_0 21to13_1 14to13_0 14to13_1 7to13_0 7to13_1 12to13_0 12to13_1 :13_w1_0 :13_w2_0 :13_w3_0 :13_w0_0" intLanes=":13_0_0 :13_1_0 :13_2_0 :13_3_0 :13_4_0 :13_5_0 :13_6_0 :13_7_0 :13_8_0 :13_9_0 :13_10_0 :13_11_0 :13_12_0 :13_13_0 :13_14_0 :13_15_0 :13_c0_0 :13_c1_0 :13_c2_0 :13_c3_0" shape="236.26,373.89 243.71,366.63 243.16,365.84 243.16,365.56 243.36,365.36 243.74,365.24 244.31,365.20 244.31,354.80 241.53,354.74 239.25,354.58 237.48,354.30 236.21,353.91 235.45,353.41 235.20,352.80 224.80,352.80 224.58,353.91 224.30,354.30 223.91,354.58 223.41,354.74 222.80,354.80 222.80,365.20 226.52,366.17 228.67,367.37 231.00,369.06 233.53,371.23">
        <request index="0"  response="10000000000000000000" foes="10011000010000100000" cont="0"/>
        <request index="1"  response="00000111000000000000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100110001100000000" foes="00110110001111100000" cont="0"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110100001000001000" cont="0"/>
        <request index="5"  response="00000000000000000111" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000011000000000110" foes="01100111111000000110" cont="0"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100010000010000100" cont="0"/>
        <request index="9"  response="00000000000001110000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000000000001100011" foes="11001110000001100011" cont="0"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000100001000010" cont="0"/>
        <request index="13" response="00000000011100000000" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000011001110000" foes="10010000011001111110" cont="0"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="0"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>
    <junction id="14" type="right_before_left" x="400.00" y="360.00" incLanes="15to14_0 15to14_1 9to14_0 9to14_1 13to14_0 13to14_1 :14_w1_0 :14_w2_0 :14_w0_0" intLanes=":14_0_0 :14_1_0 :14_2_0 :14_3_0 :14_4_0 :14_5_0 :14_6_0 :14_7_0 :14_8_0 :14_c0_0 :14_c1_0 :14_c2_0" shape="409.07,365.20 409.07,354.80 408.03,354.59 407.72,354.32 407.56,353.95 407.54,353.47 407.67,352.89 397.74,349.79 396.65,352.57 396.07,353.55 395.46,354.24 394.83,354.66 394.18,354.80 394.18,365.20">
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
    <junction id="15" type="right_before_left" x="590.00" y="360.00" incLanes="16to15_0 16to15_1 10to15_0 10to15_1 14to15_0 14to15_1 :15_w1_0 :15_w2_0 :15_w0_0" intLanes=":15_0_0 :15_1_0 :15_2_0 :15_3_0 :15_4_0 :15_5_0 :15_6_0 :15_7_0 :15_8_0 :15_c0_0 :15_c1_0 :15_c2_0" shape="590.99,366.97 596.85,358.38 595.93,357.26 595.61,356.42 595.38,355.40 595.25,354.19 595.20,352.80 584.80,352.80 584.58,353.91 584.30,354.30 583.91,354.58 583.41,354.74 582.80,354.80 582.80,365.20 586.02,365.13 587.17,365.20 588.26,365.46 589.48,366.02">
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
    <junction id="16" type="right_before_left" x="634.00" y="390.00" incLanes="23to16_0 23to16_1 17to16_0 17to16_1 15to16_0 15to16_1 :16_w1_0 :16_w2_0 :16_w0_0" intLanes=":16_0_0 :16_1_0 :16_2_0 :16_3_0 :16_4_0 :16_5_0 :16_6_0 :16_7_0 :16_8_0 :16_c0_0 :16_c1_0 :16_c2_0" shape="629.98,398.08 640.26,396.50 640.31,395.37 640.53,394.95 640.87,394.63 641.34,394.41 641.94,394.28 640.70,383.96 637.87,384.44 636.83,384.57 635.84,384.49 634.75,384.10 633.41,383.30 627.55,391.90 628.56,393.08 628.99,394.01 629.37,395.14 629.70,396.50">
        <request index="0"  response="100000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="001000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="000000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="000000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000000111" foes="000010001111" cont="0"/>
        <request index="10" response="000001111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111010000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="17" type="right_before_left" x="800.00" y="370.00" incLanes="24to17_0 24to17_1 11to17_0 11to17_1 16to17_0 16to17_1 :17_w1_0 :17_w2_0 :17_w0_0" intLanes=":17_0_0 :17_1_0 :17_2_0 :17_3_0 :17_4_0 :17_5_0 :17_6_0 :17_7_0 :17_8_0 :17_c0_0 :17_c1_0 :17_c2_0" shape="794.80,377.86 805.20,377.86 804.84,374.41 803.76,370.95 801.97,367.48 799.46,363.99 796.23,360.49 792.28,356.98 785.70,365.03 786.34,365.76 786.37,366.04 786.20,366.26 785.83,366.43 785.27,366.54 786.51,376.86 789.04,376.61 791.12,376.53 792.73,376.61 793.88,376.86 794.57,377.28">
        <request index="0"  response="100000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="000011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="000000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="010000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000001111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111010" foes="000001111010" cont="0"/>
        <request index="11" response="000111000000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="18" type="priority" x="60.00" y="510.00" incLanes="19to18_0 19to18_1 12to18_0 12to18_1 :18_w1_0" intLanes=":18_0_0 :18_1_0 :18_c0_0" shape="61.34,516.14 65.20,506.48 54.80,506.48 54.98,508.70 55.53,510.68 56.43,512.41 57.71,513.90 59.34,515.14">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="19" type="right_before_left" x="230.00" y="510.00" incLanes="25to19_0 25to19_1 20to19_0 20to19_1 18to19_0 18to19_1 :19_w1_0 :19_w2_0 :19_w0_0" intLanes=":19_0_0 :19_1_0 :19_2_0 :19_3_0 :19_4_0 :19_5_0 :19_6_0 :19_7_0 :19_8_0 :19_c0_0 :19_c1_0 :19_c2_0" shape="226.85,519.49 236.99,517.15 236.96,516.07 237.15,515.69 237.48,515.42 237.94,515.25 238.54,515.20 238.54,504.80 234.69,504.81 231.82,504.90 229.46,505.16 227.15,505.67 224.42,506.53 220.80,507.83 224.38,517.60 225.49,517.50 225.94,517.73 226.31,518.13 226.62,518.72">
        <request index="0"  response="100000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="001000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="000000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="000000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000000111" foes="000010001111" cont="0"/>
        <request index="10" response="000001111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111010000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="2" type="right_before_left" x="230.00" y="60.00" incLanes="7to2_0 7to2_1 3to2_0 3to2_1 1to2_0 1to2_1 :2_w1_0 :2_w2_0 :2_w0_0" intLanes=":2_0_0 :2_1_0 :2_2_0 :2_3_0 :2_4_0 :2_5_0 :2_6_0 :2_7_0 :2_8_0 :2_c0_0 :2_c1_0 :2_c2_0" shape="224.80,67.20 235.20,67.20 235.42,66.09 235.70,65.70 236.09,65.42 236.59,65.26 237.20,65.20 237.20,54.80 234.94,54.81 233.25,54.80 231.86,54.69 230.50,54.43 228.91,53.92 226.81,53.12 222.94,62.78 223.97,63.60 224.34,64.25 224.59,65.07 224.75,66.06">
        <request index="0"  response="100000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="001000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="000000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="000000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000000111" foes="000010001111" cont="0"/>
        <request index="10" response="000001111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111010000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="20" type="right_before_left" x="380.00" y="510.00" incLanes="22to20_0 22to20_1 21to20_0 21to20_1 19to20_0 19to20_1 :20_w1_0 :20_w2_0 :20_w0_0" intLanes=":20_0_0 :20_1_0 :20_2_0 :20_3_0 :20_4_0 :20_5_0 :20_6_0 :20_7_0 :20_8_0 :20_c0_0 :20_c1_0 :20_c2_0" shape="384.14,515.20 384.14,504.80 381.25,504.49 379.32,503.61 377.94,502.25 375.31,498.37 373.27,496.01 365.95,503.39 366.51,504.17 366.51,504.45 366.32,504.64 365.94,504.76 365.37,504.80 365.37,515.20">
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
    <junction id="21" type="priority" x="266.00" y="397.00" incLanes="20to21_0 20to21_1 13to21_0 13to21_1 :21_w1_0" intLanes=":21_0_0 :21_1_0 :21_c0_0" shape="263.75,402.10 271.08,394.71 268.34,391.95 260.88,399.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="22" type="right_before_left" x="492.00" y="510.00" incLanes="23to22_0 23to22_1 20to22_0 20to22_1 26to22_0 26to22_1 :22_w1_0 :22_w2_0 :22_w0_0" intLanes=":22_0_0 :22_1_0 :22_2_0 :22_3_0 :22_4_0 :22_5_0 :22_6_0 :22_7_0 :22_8_0 :22_c0_0 :22_c1_0 :22_c2_0" shape="498.98,512.55 494.68,503.07 492.70,503.93 491.18,504.45 489.88,504.72 488.53,504.82 486.90,504.82 484.73,504.80 484.73,515.20 485.84,515.42 486.22,515.70 486.50,516.09 486.66,516.59 486.70,517.20 497.10,517.34 497.33,515.04 497.60,514.16 497.96,513.45 498.42,512.91">
        <request index="0"  response="100000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="000011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="000000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="010000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000001111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111010" foes="000001111010" cont="0"/>
        <request index="11" response="000111000000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="23" type="right_before_left" x="642.00" y="442.00" incLanes="24to23_0 24to23_1 16to23_0 16to23_1 22to23_0 22to23_1 :23_w1_0 :23_w2_0 :23_w0_0" intLanes=":23_0_0 :23_1_0 :23_2_0 :23_3_0 :23_4_0 :23_5_0 :23_6_0 :23_7_0 :23_8_0 :23_c0_0 :23_c1_0 :23_c2_0" shape="643.47,448.52 648.07,439.20 647.28,438.53 646.96,438.02 646.69,437.41 646.48,436.67 646.31,435.83 636.03,437.41 636.01,438.30 635.86,438.68 635.63,439.00 635.31,439.28 634.89,439.51 639.19,448.98 640.87,448.39 641.62,448.25 642.30,448.23 642.92,448.32">
        <request index="0"  response="100000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="001000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="010000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000000111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111000000" foes="000111010001" cont="0"/>
    </junction>
    <junction id="24" type="right_before_left" x="800.00" y="520.00" incLanes="17to24_0 17to24_1 23to24_0 23to24_1 27to24_0 27to24_1 :24_w1_0 :24_w2_0 :24_w0_0" intLanes=":24_0_0 :24_1_0 :24_2_0 :24_3_0 :24_4_0 :24_5_0 :24_6_0 :24_7_0 :24_8_0 :24_c0_0 :24_c1_0 :24_c2_0" shape="805.20,509.63 794.80,509.63 794.60,510.65 794.35,510.91 794.00,511.02 793.55,510.96 793.01,510.75 788.40,520.07 789.96,521.08 790.38,521.58 790.54,522.08 790.46,522.58 790.13,523.07 797.80,530.10 800.90,526.55 802.99,523.64 804.26,520.94 804.91,517.99 805.16,514.37">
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
    <junction id="25" type="priority" x="260.00" y="640.00" incLanes="26to25_0 26to25_1 19to25_0 19to25_1 :25_w1_0" intLanes=":25_0_0 :25_1_0 :25_c0_0" shape="261.12,645.86 264.41,635.99 254.28,638.33 255.62,641.69 256.64,643.05 257.90,644.20 259.40,645.13">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="0"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="26" type="right_before_left" x="490.00" y="660.00" incLanes="27to26_0 27to26_1 22to26_0 22to26_1 25to26_0 25to26_1 :26_w1_0 :26_w2_0 :26_w0_0" intLanes=":26_0_0 :26_1_0 :26_2_0 :26_3_0 :26_4_0 :26_5_0 :26_6_0 :26_7_0 :26_8_0 :26_c0_0 :26_c1_0 :26_c2_0" shape="498.30,664.40 497.27,654.05 496.16,653.94 495.78,653.70 495.51,653.34 495.35,652.85 495.30,652.25 484.90,652.11 484.66,654.06 484.38,654.77 483.99,655.31 483.49,655.68 482.88,655.87 484.53,666.14">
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
    <junction id="27" type="priority" x="690.00" y="640.00" incLanes="24to27_0 24to27_1 26to27_0 26to27_1 :27_w1_0" intLanes=":27_0_0 :27_1_0 :27_c0_0" shape="695.17,642.05 687.51,635.02 688.54,645.37 691.35,644.95 692.30,644.60 693.16,644.04 694.07,643.22">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="3" type="priority" x="400.00" y="60.00" incLanes="4to3_0 4to3_1 2to3_0 2to3_1 :3_w1_0" intLanes=":3_0_0 :3_1_0 :3_c0_0" shape="402.00,65.20 402.00,54.80 398.00,54.80 398.00,65.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="4" type="priority" x="590.00" y="60.00" incLanes="5to4_0 5to4_1 3to4_0 3to4_1 :4_w1_0" intLanes=":4_0_0 :4_1_0 :4_c0_0" shape="592.00,65.20 592.00,54.80 588.00,54.80 588.00,65.20">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="5" type="priority" x="800.00" y="60.00" incLanes="4to5_0 4to5_1 11to5_0 11to5_1 :5_w1_0" intLanes=":5_0_0 :5_2_0 :5_c0_0" shape="788.05,54.80 788.05,65.20 795.66,72.29 799.97,66.95 802.05,62.57 801.90,59.17 799.52,56.74 794.90,55.29">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="100" foes="100" cont="1"/>
        <request index="2" response="001" foes="011" cont="0"/>
    </junction>
    <junction id="6" type="right_before_left" x="60.00" y="210.00" incLanes="12to6_0 12to6_1 7to6_0 7to6_1 1to6_0 1to6_1 :6_w1_0 :6_w2_0 :6_w0_0" intLanes=":6_0_0 :6_1_0 :6_2_0 :6_3_0 :6_4_0 :6_5_0 :6_6_0 :6_7_0 :6_8_0 :6_c0_0 :6_c1_0 :6_c2_0" shape="54.80,217.20 65.20,217.20 65.42,216.09 65.70,215.70 66.09,215.42 66.59,215.26 67.20,215.20 67.20,204.80 66.09,204.58 65.70,204.30 65.42,203.91 65.26,203.41 65.20,202.80 54.80,202.80">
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
    <junction id="7" type="right_before_left" x="230.00" y="210.00" incLanes="13to7_0 13to7_1 8to7_0 8to7_1 2to7_0 2to7_1 6to7_0 6to7_1 :7_w1_0 :7_w2_0 :7_w3_0 :7_w0_0" intLanes=":7_0_0 :7_1_0 :7_2_0 :7_3_0 :7_4_0 :7_5_0 :7_6_0 :7_7_0 :7_8_0 :7_9_0 :7_10_0 :7_11_0 :7_12_0 :7_13_0 :7_14_0 :7_15_0 :7_c0_0 :7_c1_0 :7_c2_0 :7_c3_0" shape="224.80,217.20 235.20,217.20 235.49,215.91 235.85,215.44 236.36,215.09 237.01,214.86 237.81,214.75 237.20,204.37 236.09,204.21 235.70,203.96 235.42,203.58 235.26,203.09 235.20,202.49 224.80,202.49 224.58,203.77 224.30,204.22 223.91,204.54 223.41,204.74 222.80,204.80 222.80,215.20 223.91,215.42 224.30,215.70 224.58,216.09 224.74,216.59">
        <request index="0"  response="10000000000000000000" foes="10011000010000100000" cont="0"/>
        <request index="1"  response="00000111000000000000" foes="01010111110001100000" cont="0"/>
        <request index="2"  response="00100110011100000000" foes="00110110011111100000" cont="0"/>
        <request index="3"  response="00000100001000010000" foes="00010100001000010000" cont="0"/>
        <request index="4"  response="00010000000000000000" foes="00110100001000001000" cont="0"/>
        <request index="5"  response="00000000000000000111" foes="10101100011000000111" cont="0"/>
        <request index="6"  response="01000011000000000110" foes="01100111111000000110" cont="0"/>
        <request index="7"  response="00000010000100000100" foes="00100010000100000100" cont="0"/>
        <request index="8"  response="00100000000000000000" foes="01100010000010000100" cont="0"/>
        <request index="9"  response="00000000000001110000" foes="01010110000001111100" cont="0"/>
        <request index="10" response="10000000000001100011" foes="11001110000001100111" cont="0"/>
        <request index="11" response="00000001000001000010" foes="01000001000001000010" cont="0"/>
        <request index="12" response="01000000000000000000" foes="11000000100001000010" cont="0"/>
        <request index="13" response="00000000011100000000" foes="10100000011111000110" cont="0"/>
        <request index="14" response="00010000011001110000" foes="10010000011001111110" cont="0"/>
        <request index="15" response="00000000010000100001" foes="10000000010000100001" cont="0"/>
        <request index="16" response="00000000001000001111" foes="00000100001000011111" cont="0"/>
        <request index="17" response="00000010000011110000" foes="00000010000111110100" cont="0"/>
        <request index="18" response="00000000111100000010" foes="00000001111101000010" cont="0"/>
        <request index="19" response="00001111000000100000" foes="00001111010000100001" cont="0"/>
    </junction>
    <junction id="8" type="priority" x="400.00" y="200.00" incLanes="9to8_0 9to8_1 7to8_0 7to8_1 :8_w1_0" intLanes=":8_0_0 :8_1_0 :8_c0_0" shape="398.31,205.31 404.81,197.19 402.50,195.52 401.56,195.10 400.55,194.90 399.32,194.86 397.70,194.93">
        <request index="0" response="000" foes="100" cont="0"/>
        <request index="1" response="000" foes="100" cont="0"/>
        <request index="2" response="011" foes="011" cont="0"/>
    </junction>
    <junction id="9" type="right_before_left" x="440.00" y="232.00" incLanes="10to9_0 10to9_1 8to9_0 8to9_1 14to9_0 14to9_1 :9_w1_0 :9_w2_0 :9_w0_0" intLanes=":9_0_0 :9_1_0 :9_2_0 :9_3_0 :9_4_0 :9_5_0 :9_6_0 :9_7_0 :9_8_0 :9_c0_0 :9_c1_0 :9_c2_0" shape="445.47,236.45 443.96,226.16 442.34,226.17 441.56,226.00 440.79,225.71 440.04,225.31 439.30,224.78 432.81,232.90 433.41,233.58 433.57,233.96 433.65,234.37 433.63,234.81 433.53,235.27 443.46,238.37 443.92,237.40 444.23,237.04 444.59,236.76 445.00,236.57">
        <request index="0"  response="100000000000" foes="101100010000" cont="0"/>
        <request index="1"  response="010011000000" foes="011011110000" cont="0"/>
        <request index="2"  response="000010001000" foes="001010001000" cont="0"/>
        <request index="3"  response="001000000000" foes="011010000100" cont="0"/>
        <request index="4"  response="100000000011" foes="110110000011" cont="0"/>
        <request index="5"  response="000001000010" foes="010001000010" cont="0"/>
        <request index="6"  response="010000000000" foes="110000100010" cont="0"/>
        <request index="7"  response="001000011000" foes="101000011110" cont="0"/>
        <request index="8"  response="000000010001" foes="100000010001" cont="0"/>
        <request index="9"  response="000000000111" foes="000010001111" cont="0"/>
        <request index="10" response="000000111000" foes="000001111010" cont="0"/>
        <request index="11" response="000111000000" foes="000111010001" cont="0"/>
    </junction>

    <junction id=":5_2_0" type="internal" x="792.05" y="65.80" incLanes=":5_1_0" intLanes=":5_c0_0"/>

    <connection from="10to11" to="11to5" fromLane="1" toLane="1" via=":11_6_0" dir="r" state="="/>
    <connection from="10to11" to="11to17" fromLane="1" toLane="1" via=":11_7_0" dir="s" state="="/>
    <connection from="10to11" to="11to10" fromLane="1" toLane="1" via=":11_8_0" dir="t" state="="/>
    <connection from="10to15" to="15to16" fromLane="1" toLane="1" via=":15_3_0" dir="r" state="="/>
    <connection from="10to15" to="15to14" fromLane="1" toLane="1" via=":15_4_0" dir="l" state="="/>
    <connection from="10to15" to="15to10" fromLane="1" toLane="1" via=":15_5_0" dir="t" state="="/>
    <connection from="10to9" to="9to14" fromLane="1" toLane="1" via=":9_0_0" dir="r" state="="/>
    <connection from="10to9" to="9to8" fromLane="1" toLane="1" via=":9_1_0" dir="l" state="="/>
    <connection from="10to9" to="9to10" fromLane="1" toLane="1" via=":9_2_0" dir="t" state="="/>
    <connection from="11to10" to="10to15" fromLane="1" toLane="1" via=":10_3_0" dir="r" state="="/>
    <connection from="11to10" to="10to9" fromLane="1" toLane="1" via=":10_4_0" dir="s" state="="/>
    <connection from="11to10" to="10to11" fromLane="1" toLane="1" via=":10_5_0" dir="t" state="="/>
    <connection from="11to17" to="17to24" fromLane="1" toLane="1" via=":17_3_0" dir="L" state="M"/>
    <connection from="11to17" to="17to16" fromLane="1" toLane="1" via=":17_4_0" dir="l" state="="/>
    <connection from="11to17" to="17to11" fromLane="1" toLane="1" via=":17_5_0" dir="t" state="="/>
    <connection from="11to5" to="5to4" fromLane="1" toLane="1" via=":5_1_0" dir="r" state="m"/>
    <connection from="12to13" to="13to7" fromLane="1" toLane="1" via=":13_12_0" dir="r" state="="/>
    <connection from="12to13" to="13to14" fromLane="1" toLane="1" via=":13_13_0" dir="s" state="="/>
    <connection from="12to13" to="13to21" fromLane="1" toLane="1" via=":13_14_0" dir="l" state="="/>
    <connection from="12to13" to="13to12" fromLane="1" toLane="1" via=":13_15_0" dir="t" state="="/>
    <connection from="12to18" to="18to19" fromLane="1" toLane="1" via=":18_1_0" dir="r" state="m"/>
    <connection from="12to6" to="6to1" fromLane="1" toLane="1" via=":6_0_0" dir="s" state="M"/>
    <connection from="12to6" to="6to7" fromLane="1" toLane="1" via=":6_1_0" dir="l" state="="/>
    <connection from="12to6" to="6to12" fromLane="1" toLane="1" via=":6_2_0" dir="t" state="="/>
    <connection from="13to12" to="12to18" fromLane="1" toLane="1" via=":12_3_0" dir="r" state="="/>
    <connection from="13to12" to="12to6" fromLane="1" toLane="1" via=":12_4_0" dir="l" state="="/>
    <connection from="13to12" to="12to13" fromLane="1" toLane="1" via=":12_5_0" dir="t" state="="/>
    <connection from="13to14" to="14to9" fromLane="1" toLane="1" via=":14_6_0" dir="r" state="="/>
    <connection from="13to14" to="14to15" fromLane="1" toLane="1" via=":14_7_0" dir="s" state="="/>
    <connection from="13to14" to="14to13" fromLane="1" toLane="1" via=":14_8_0" dir="t" state="="/>
    <connection from="13to21" to="21to20" fromLane="1" toLane="1" via=":21_1_0" dir="s" state="M"/>
    <connection from="13to7" to="7to6" fromLane="1" toLane="1" via=":7_0_0" dir="r" state="="/>
    <connection from="13to7" to="7to2" fromLane="1" toLane="1" via=":7_1_0" dir="s" state="="/>
    <connection from="13to7" to="7to8" fromLane="1" toLane="1" via=":7_2_0" dir="l" state="="/>
    <connection from="13to7" to="7to13" fromLane="1" toLane="1" via=":7_3_0" dir="t" state="="/>
    <connection from="14to13" to="13to21" fromLane="1" toLane="1" via=":13_4_0" dir="r" state="="/>
    <connection from="14to13" to="13to12" fromLane="1" toLane="1" via=":13_5_0" dir="s" state="="/>
    <connection from="14to13" to="13to7" fromLane="1" toLane="1" via=":13_6_0" dir="l" state="="/>
    <connection from="14to13" to="13to14" fromLane="1" toLane="1" via=":13_7_0" dir="t" state="="/>
    <connection from="14to15" to="15to10" fromLane="1" toLane="1" via=":15_6_0" dir="r" state="="/>
    <connection from="14to15" to="15to16" fromLane="1" toLane="1" via=":15_7_0" dir="s" state="="/>
    <connection from="14to15" to="15to14" fromLane="1" toLane="1" via=":15_8_0" dir="t" state="="/>
    <connection from="14to9" to="9to8" fromLane="1" toLane="1" via=":9_6_0" dir="r" state="="/>
    <connection from="14to9" to="9to10" fromLane="1" toLane="1" via=":9_7_0" dir="l" state="="/>
    <connection from="14to9" to="9to14" fromLane="1" toLane="1" via=":9_8_0" dir="t" state="="/>
    <connection from="15to10" to="10to9" fromLane="1" toLane="1" via=":10_0_0" dir="r" state="="/>
    <connection from="15to10" to="10to11" fromLane="1" toLane="1" via=":10_1_0" dir="l" state="="/>
    <connection from="15to10" to="10to15" fromLane="1" toLane="1" via=":10_2_0" dir="t" state="="/>
    <connection from="15to14" to="14to13" fromLane="1" toLane="1" via=":14_0_0" dir="s" state="M"/>
    <connection from="15to14" to="14to9" fromLane="1" toLane="1" via=":14_1_0" dir="l" state="="/>
    <connection from="15to14" to="14to15" fromLane="1" toLane="1" via=":14_2_0" dir="t" state="="/>
    <connection from="15to16" to="16to17" fromLane="1" toLane="1" via=":16_6_0" dir="s" state="M"/>
    <connection from="15to16" to="16to23" fromLane="1" toLane="1" via=":16_7_0" dir="l" state="="/>
    <connection from="15to16" to="16to15" fromLane="1" toLane="1" via=":16_8_0" dir="t" state="="/>
    <connection from="16to15" to="15to14" fromLane="1" toLane="1" via=":15_0_0" dir="s" state="M"/>
    <connection from="16to15" to="15to10" fromLane="1" toLane="1" via=":15_1_0" dir="l" state="="/>
    <connection from="16to15" to="15to16" fromLane="1" toLane="1" via=":15_2_0" dir="t" state="="/>
    <connection from="16to17" to="17to11" fromLane="1" toLane="1" via=":17_6_0" dir="r" state="="/>
    <connection from="16to17" to="17to24" fromLane="1" toLane="1" via=":17_7_0" dir="l" state="="/>
    <connection from="16to17" to="17to16" fromLane="1" toLane="1" via=":17_8_0" dir="t" state="="/>
    <connection from="16to23" to="23to24" fromLane="1" toLane="1" via=":23_3_0" dir="r" state="="/>
    <connection from="16to23" to="23to22" fromLane="1" toLane="1" via=":23_4_0" dir="l" state="="/>
    <connection from="16to23" to="23to16" fromLane="1" toLane="1" via=":23_5_0" dir="t" state="="/>
    <connection from="17to11" to="11to10" fromLane="1" toLane="1" via=":11_0_0" dir="s" state="M"/>
    <connection from="17to11" to="11to5" fromLane="1" toLane="1" via=":11_1_0" dir="l" state="="/>
    <connection from="17to11" to="11to17" fromLane="1" toLane="1" via=":11_2_0" dir="t" state="="/>
    <connection from="17to16" to="16to23" fromLane="1" toLane="1" via=":16_3_0" dir="r" state="="/>
    <connection from="17to16" to="16to15" fromLane="1" toLane="1" via=":16_4_0" dir="s" state="="/>
    <connection from="17to16" to="16to17" fromLane="1" toLane="1" via=":16_5_0" dir="t" state="="/>
    <connection from="17to24" to="24to27" fromLane="1" toLane="1" via=":24_0_0" dir="s" state="M"/>
    <connection from="17to24" to="24to23" fromLane="1" toLane="1" via=":24_1_0" dir="l" state="="/>
    <connection from="17to24" to="24to17" fromLane="1" toLane="1" via=":24_2_0" dir="t" state="="/>
    <connection from="18to12" to="12to6" fromLane="1" toLane="1" via=":12_0_0" dir="s" state="M"/>
    <connection from="18to12" to="12to13" fromLane="1" toLane="1" via=":12_1_0" dir="l" state="="/>
    <connection from="18to12" to="12to18" fromLane="1" toLane="1" via=":12_2_0" dir="t" state="="/>
    <connection from="18to19" to="19to20" fromLane="1" toLane="1" via=":19_6_0" dir="s" state="M"/>
    <connection from="18to19" to="19to25" fromLane="1" toLane="1" via=":19_7_0" dir="l" state="="/>
    <connection from="18to19" to="19to18" fromLane="1" toLane="1" via=":19_8_0" dir="t" state="="/>
    <connection from="19to18" to="18to12" fromLane="1" toLane="1" via=":18_0_0" dir="l" state="M"/>
    <connection from="19to20" to="20to21" fromLane="1" toLane="1" via=":20_6_0" dir="r" state="="/>
    <connection from="19to20" to="20to22" fromLane="1" toLane="1" via=":20_7_0" dir="s" state="="/>
    <connection from="19to20" to="20to19" fromLane="1" toLane="1" via=":20_8_0" dir="t" state="="/>
    <connection from="19to25" to="25to26" fromLane="1" toLane="1" via=":25_1_0" dir="r" state="m"/>
    <connection from="1to2" to="2to3" fromLane="1" toLane="1" via=":2_6_0" dir="s" state="M"/>
    <connection from="1to2" to="2to7" fromLane="1" toLane="1" via=":2_7_0" dir="l" state="="/>
    <connection from="1to2" to="2to1" fromLane="1" toLane="1" via=":2_8_0" dir="t" state="="/>
    <connection from="1to6" to="6to7" fromLane="1" toLane="1" via=":6_6_0" dir="r" state="="/>
    <connection from="1to6" to="6to12" fromLane="1" toLane="1" via=":6_7_0" dir="s" state="="/>
    <connection from="1to6" to="6to1" fromLane="1" toLane="1" via=":6_8_0" dir="t" state="="/>
    <connection from="20to19" to="19to25" fromLane="1" toLane="1" via=":19_3_0" dir="r" state="="/>
    <connection from="20to19" to="19to18" fromLane="1" toLane="1" via=":19_4_0" dir="s" state="="/>
    <connection from="20to19" to="19to20" fromLane="1" toLane="1" via=":19_5_0" dir="t" state="="/>
    <connection from="20to21" to="21to13" fromLane="1" toLane="1" via=":21_0_0" dir="s" state="M"/>
    <connection from="20to22" to="22to23" fromLane="1" toLane="1" via=":22_3_0" dir="s" state="M"/>
    <connection from="20to22" to="22to26" fromLane="1" toLane="1" via=":22_4_0" dir="l" state="="/>
    <connection from="20to22" to="22to20" fromLane="1" toLane="1" via=":22_5_0" dir="t" state="="/>
    <connection from="21to13" to="13to12" fromLane="1" toLane="1" via=":13_0_0" dir="r" state="="/>
    <connection from="21to13" to="13to7" fromLane="1" toLane="1" via=":13_1_0" dir="L" state="="/>
    <connection from="21to13" to="13to14" fromLane="1" toLane="1" via=":13_2_0" dir="l" state="="/>
    <connection from="21to13" to="13to21" fromLane="1" toLane="1" via=":13_3_0" dir="t" state="="/>
    <connection from="21to20" to="20to22" fromLane="1" toLane="1" via=":20_3_0" dir="r" state="="/>
    <connection from="21to20" to="20to19" fromLane="1" toLane="1" via=":20_4_0" dir="l" state="="/>
    <connection from="21to20" to="20to21" fromLane="1" toLane="1" via=":20_5_0" dir="t" state="="/>
    <connection from="22to20" to="20to19" fromLane="1" toLane="1" via=":20_0_0" dir="s" state="M"/>
    <connection from="22to20" to="20to21" fromLane="1" toLane="1" via=":20_1_0" dir="l" state="="/>
    <connection from="22to20" to="20to22" fromLane="1" toLane="1" via=":20_2_0" dir="t" state="="/>
    <connection from="22to23" to="23to16" fromLane="1" toLane="1" via=":23_6_0" dir="r" state="="/>
    <connection from="22to23" to="23to24" fromLane="1" toLane="1" via=":23_7_0" dir="l" state="="/>
    <connection from="22to23" to="23to22" fromLane="1" toLane="1" via=":23_8_0" dir="t" state="="/>
    <connection from="22to26" to="26to27" fromLane="1" toLane="1" via=":26_3_0" dir="r" state="="/>
    <connection from="22to26" to="26to25" fromLane="1" toLane="1" via=":26_4_0" dir="l" state="="/>
    <connection from="22to26" to="26to22" fromLane="1" toLane="1" via=":26_5_0" dir="t" state="="/>
    <connection from="23to16" to="16to15" fromLane="1" toLane="1" via=":16_0_0" dir="r" state="="/>
    <connection from="23to16" to="16to17" fromLane="1" toLane="1" via=":16_1_0" dir="l" state="="/>
    <connection from="23to16" to="16to23" fromLane="1" toLane="1" via=":16_2_0" dir="t" state="="/>
    <connection from="23to22" to="22to26" fromLane="1" toLane="1" via=":22_0_0" dir="r" state="="/>
    <connection from="23to22" to="22to20" fromLane="1" toLane="1" via=":22_1_0" dir="s" state="="/>
    <connection from="23to22" to="22to23" fromLane="1" toLane="1" via=":22_2_0" dir="t" state="="/>
    <connection from="23to24" to="24to17" fromLane="1" toLane="1" via=":24_3_0" dir="r" state="="/>
    <connection from="23to24" to="24to27" fromLane="1" toLane="1" via=":24_4_0" dir="l" state="="/>
    <connection from="23to24" to="24to23" fromLane="1" toLane="1" via=":24_5_0" dir="t" state="="/>
    <connection from="24to17" to="17to16" fromLane="1" toLane="1" via=":17_0_0" dir="r" state="="/>
    <connection from="24to17" to="17to11" fromLane="1" toLane="1" via=":17_1_0" dir="R" state="="/>
    <connection from="24to17" to="17to24" fromLane="1" toLane="1" via=":17_2_0" dir="t" state="="/>
    <connection from="24to23" to="23to22" fromLane="1" toLane="1" via=":23_0_0" dir="r" state="="/>
    <connection from="24to23" to="23to16" fromLane="1" toLane="1" via=":23_1_0" dir="l" state="="/>
    <connection from="24to23" to="23to24" fromLane="1" toLane="1" via=":23_2_0" dir="t" state="="/>
    <connection from="24to27" to="27to26" fromLane="1" toLane="1" via=":27_0_0" dir="s" state="M"/>
    <connection from="25to19" to="19to18" fromLane="1" toLane="1" via=":19_0_0" dir="r" state="="/>
    <connection from="25to19" to="19to20" fromLane="1" toLane="1" via=":19_1_0" dir="l" state="="/>
    <connection from="25to19" to="19to25" fromLane="1" toLane="1" via=":19_2_0" dir="t" state="="/>
    <connection from="25to26" to="26to22" fromLane="1" toLane="1" via=":26_6_0" dir="r" state="="/>
    <connection from="25to26" to="26to27" fromLane="1" toLane="1" via=":26_7_0" dir="s" state="="/>
    <connection from="25to26" to="26to25" fromLane="1" toLane="1" via=":26_8_0" dir="t" state="="/>
    <connection from="26to22" to="22to20" fromLane="1" toLane="1" via=":22_6_0" dir="r" state="="/>
    <connection from="26to22" to="22to23" fromLane="1" toLane="1" via=":22_7_0" dir="l" state="="/>
    <connection from="26to22" to="22to26" fromLane="1" toLane="1" via=":22_8_0" dir="t" state="="/>
    <connection from="26to25" to="25to19" fromLane="1" toLane="1" via=":25_0_0" dir="l" state="M"/>
    <connection from="26to27" to="27to24" fromLane="1" toLane="1" via=":27_1_0" dir="s" state="M"/>
    <connection from="27to24" to="24to23" fromLane="1" toLane="1" via=":24_6_0" dir="r" state="="/>
    <connection from="27to24" to="24to17" fromLane="1" toLane="1" via=":24_7_0" dir="s" state="="/>
    <connection from="27to24" to="24to27" fromLane="1" toLane="1" via=":24_8_0" dir="t" state="="/>
    <connection from="27to26" to="26to25" fromLane="1" toLane="1" via=":26_0_0" dir="s" state="M"/>
    <connection from="27to26" to="26to22" fromLane="1" toLane="1" via=":26_1_0" dir="l" state="="/>
    <connection from="27to26" to="26to27" fromLane="1" toLane="1" via=":26_2_0" dir="t" state="="/>
    <connection from="2to1" to="1to6" fromLane="1" toLane="1" via=":1_1_0" dir="r" state="m"/>
    <connection from="2to3" to="3to4" fromLane="1" toLane="1" via=":3_1_0" dir="s" state="M"/>
    <connection from="2to7" to="7to8" fromLane="1" toLane="1" via=":7_8_0" dir="r" state="="/>
    <connection from="2to7" to="7to13" fromLane="1" toLane="1" via=":7_9_0" dir="s" state="="/>
    <connection from="2to7" to="7to6" fromLane="1" toLane="1" via=":7_10_0" dir="l" state="="/>
    <connection from="2to7" to="7to2" fromLane="1" toLane="1" via=":7_11_0" dir="t" state="="/>
    <connection from="3to2" to="2to7" fromLane="1" toLane="1" via=":2_3_0" dir="r" state="="/>
    <connection from="3to2" to="2to1" fromLane="1" toLane="1" via=":2_4_0" dir="s" state="="/>
    <connection from="3to2" to="2to3" fromLane="1" toLane="1" via=":2_5_0" dir="t" state="="/>
    <connection from="3to4" to="4to5" fromLane="1" toLane="1" via=":4_1_0" dir="s" state="M"/>
    <connection from="4to3" to="3to2" fromLane="1" toLane="1" via=":3_0_0" dir="s" state="M"/>
    <connection from="4to5" to="5to11" fromLane="1" toLane="1" via=":5_0_0" dir="l" state="M"/>
    <connection from="5to11" to="11to17" fromLane="1" toLane="1" via=":11_3_0" dir="r" state="="/>
    <connection from="5to11" to="11to10" fromLane="1" toLane="1" via=":11_4_0" dir="l" state="="/>
    <connection from="5to11" to="11to5" fromLane="1" toLane="1" via=":11_5_0" dir="t" state="="/>
    <connection from="5to4" to="4to3" fromLane="1" toLane="1" via=":4_0_0" dir="s" state="M"/>
    <connection from="6to1" to="1to2" fromLane="1" toLane="1" via=":1_0_0" dir="l" state="M"/>
    <connection from="6to12" to="12to13" fromLane="1" toLane="1" via=":12_6_0" dir="r" state="="/>
    <connection from="6to12" to="12to18" fromLane="1" toLane="1" via=":12_7_0" dir="s" state="="/>
    <connection from="6to12" to="12to6" fromLane="1" toLane="1" via=":12_8_0" dir="t" state="="/>
    <connection from="6to7" to="7to2" fromLane="1" toLane="1" via=":7_12_0" dir="r" state="="/>
    <connection from="6to7" to="7to8" fromLane="1" toLane="1" via=":7_13_0" dir="s" state="="/>
    <connection from="6to7" to="7to13" fromLane="1" toLane="1" via=":7_14_0" dir="l" state="="/>
    <connection from="6to7" to="7to6" fromLane="1" toLane="1" via=":7_15_0" dir="t" state="="/>
    <connection from="7to13" to="13to14" fromLane="1" toLane="1" via=":13_8_0" dir="r" state="="/>
    <connection from="7to13" to="13to21" fromLane="1" toLane="1" via=":13_9_0" dir="R" state="="/>
    <connection from="7to13" to="13to12" fromLane="1" toLane="1" via=":13_10_0" dir="l" state="="/>
    <connection from="7to13" to="13to7" fromLane="1" toLane="1" via=":13_11_0" dir="t" state="="/>
    <connection from="7to2" to="2to1" fromLane="1" toLane="1" via=":2_0_0" dir="r" state="="/>
    <connection from="7to2" to="2to3" fromLane="1" toLane="1" via=":2_1_0" dir="l" state="="/>
    <connection from="7to2" to="2to7" fromLane="1" toLane="1" via=":2_2_0" dir="t" state="="/>
    <connection from="7to6" to="6to12" fromLane="1" toLane="1" via=":6_3_0" dir="r" state="="/>
    <connection from="7to6" to="6to1" fromLane="1" toLane="1" via=":6_4_0" dir="l" state="="/>
    <connection from="7to6" to="6to7" fromLane="1" toLane="1" via=":6_5_0" dir="t" state="="/>
    <connection from="7to8" to="8to9" fromLane="1" toLane="1" via=":8_1_0" dir="s" state="M"/>
    <connection from="8to7" to="7to13" fromLane="1" toLane="1" via=":7_4_0" dir="r" state="="/>
    <connection from="8to7" to="7to6" fromLane="1" toLane="1" via=":7_5_0" dir="s" state="="/>
    <connection from="8to7" to="7to2" fromLane="1" toLane="1" via=":7_6_0" dir="l" state="="/>
    <connection from="8to7" to="7to8" fromLane="1" toLane="1" via=":7_7_0" dir="t" state="="/>
    <connection from="8to9" to="9to10" fromLane="1" toLane="1" via=":9_3_0" dir="r" state="="/>
    <connection from="8to9" to="9to14" fromLane="1" toLane="1" via=":9_4_0" dir="l" state="="/>
    <connection from="8to9" to="9to8" fromLane="1" toLane="1" via=":9_5_0" dir="t" state="="/>
    <connection from="9to10" to="10to11" fromLane="1" toLane="1" via=":10_6_0" dir="s" state="M"/>
    <connection from="9to10" to="10to15" fromLane="1" toLane="1" via=":10_7_0" dir="l" state="="/>
    <connection from="9to10" to="10to9" fromLane="1" toLane="1" via=":10_8_0" dir="t" state="="/>
    <connection from="9to14" to="14to15" fromLane="1" toLane="1" via=":14_3_0" dir="r" state="="/>
    <connection from="9to14" to="14to13" fromLane="1" toLane="1" via=":14_4_0" dir="l" state="="/>
    <connection from="9to14" to="14to9" fromLane="1" toLane="1" via=":14_5_0" dir="t" state="="/>
    <connection from="9to8" to="8to7" fromLane="1" toLane="1" via=":8_0_0" dir="s" state="M"/>

    <connection from=":1_0" to="1to2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":1_1" to="1to6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":10_0" to="10to9" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":10_1" to="10to11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":10_2" to="10to15" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":10_3" to="10to15" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":10_4" to="10to9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_5" to="10to11" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":10_6" to="10to11" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":10_7" to="10to15" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":10_8" to="10to9" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":11_0" to="11to10" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":11_1" to="11to5" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":11_2" to="11to17" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":11_3" to="11to17" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":11_4" to="11to10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":11_5" to="11to5" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":11_6" to="11to5" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":11_7" to="11to17" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":11_8" to="11to10" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":12_0" to="12to6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":12_1" to="12to13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":12_2" to="12to18" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":12_3" to="12to18" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":12_4" to="12to6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":12_5" to="12to13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":12_6" to="12to13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":12_7" to="12to18" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":12_8" to="12to6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":13_0" to="13to12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":13_1" to="13to7" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":13_2" to="13to14" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":13_3" to="13to21" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":13_4" to="13to21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":13_5" to="13to12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":13_6" to="13to7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":13_7" to="13to14" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":13_8" to="13to14" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":13_9" to="13to21" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":13_10" to="13to12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":13_11" to="13to7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":13_12" to="13to7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":13_13" to="13to14" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":13_14" to="13to21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":13_15" to="13to12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":14_0" to="14to13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":14_1" to="14to9" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":14_2" to="14to15" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":14_3" to="14to15" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":14_4" to="14to13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":14_5" to="14to9" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":14_6" to="14to9" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":14_7" to="14to15" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":14_8" to="14to13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":15_0" to="15to14" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":15_1" to="15to10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":15_2" to="15to16" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":15_3" to="15to16" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":15_4" to="15to14" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":15_5" to="15to10" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":15_6" to="15to10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":15_7" to="15to16" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":15_8" to="15to14" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":16_0" to="16to15" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":16_1" to="16to17" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_2" to="16to23" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":16_3" to="16to23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":16_4" to="16to15" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_5" to="16to17" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":16_6" to="16to17" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":16_7" to="16to23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":16_8" to="16to15" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":17_0" to="17to16" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":17_1" to="17to11" fromLane="0" toLane="1" dir="R" state="M"/>
    <connection from=":17_2" to="17to24" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":17_3" to="17to24" fromLane="0" toLane="1" dir="L" state="M"/>
    <connection from=":17_4" to="17to16" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":17_5" to="17to11" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":17_6" to="17to11" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":17_7" to="17to24" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":17_8" to="17to16" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":18_0" to="18to12" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":18_1" to="18to19" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":19_0" to="19to18" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":19_1" to="19to20" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":19_2" to="19to25" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":19_3" to="19to25" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":19_4" to="19to18" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":19_5" to="19to20" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":19_6" to="19to20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":19_7" to="19to25" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":19_8" to="19to18" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":2_0" to="2to1" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_1" to="2to3" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_2" to="2to7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":2_3" to="2to7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":2_4" to="2to1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_5" to="2to3" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":2_6" to="2to3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":2_7" to="2to7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":2_8" to="2to1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":20_0" to="20to19" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":20_1" to="20to21" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":20_2" to="20to22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":20_3" to="20to22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":20_4" to="20to19" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":20_5" to="20to21" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":20_6" to="20to21" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":20_7" to="20to22" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":20_8" to="20to19" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":21_0" to="21to13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":21_1" to="21to20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":22_0" to="22to26" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":22_1" to="22to20" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":22_2" to="22to23" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":22_3" to="22to23" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":22_4" to="22to26" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":22_5" to="22to20" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":22_6" to="22to20" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":22_7" to="22to23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":22_8" to="22to26" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":23_0" to="23to22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":23_1" to="23to16" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":23_2" to="23to24" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":23_3" to="23to24" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":23_4" to="23to22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":23_5" to="23to16" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":23_6" to="23to16" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":23_7" to="23to24" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":23_8" to="23to22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":24_0" to="24to27" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":24_1" to="24to23" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":24_2" to="24to17" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":24_3" to="24to17" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":24_4" to="24to27" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":24_5" to="24to23" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":24_6" to="24to23" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":24_7" to="24to17" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":24_8" to="24to27" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":25_0" to="25to19" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":25_1" to="25to26" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":26_0" to="26to25" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26_1" to="26to22" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":26_2" to="26to27" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":26_3" to="26to27" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":26_4" to="26to25" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":26_5" to="26to22" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":26_6" to="26to22" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":26_7" to="26to27" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":26_8" to="26to25" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":27_0" to="27to26" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":27_1" to="27to24" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3_0" to="3to2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":3_1" to="3to4" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_0" to="4to3" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":4_1" to="4to5" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":5_0" to="5to11" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":5_1" to="5to4" fromLane="0" toLane="1" via=":5_2_0" dir="r" state="m"/>
    <connection from=":5_2" to="5to4" fromLane="0" toLane="1" dir="r" state="m"/>
    <connection from=":6_0" to="6to1" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_1" to="6to7" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_2" to="6to12" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":6_3" to="6to12" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":6_4" to="6to1" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":6_5" to="6to7" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":6_6" to="6to7" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":6_7" to="6to12" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":6_8" to="6to1" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":7_0" to="7to6" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":7_1" to="7to2" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":7_2" to="7to8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":7_3" to="7to13" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":7_4" to="7to13" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":7_5" to="7to6" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":7_6" to="7to2" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":7_7" to="7to8" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":7_8" to="7to8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":7_9" to="7to13" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":7_10" to="7to6" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":7_11" to="7to2" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":7_12" to="7to2" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":7_13" to="7to8" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":7_14" to="7to13" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":7_15" to="7to6" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":8_0" to="8to7" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":8_1" to="8to9" fromLane="0" toLane="1" dir="s" state="M"/>
    <connection from=":9_0" to="9to14" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":9_1" to="9to8" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_2" to="9to10" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":9_3" to="9to10" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":9_4" to="9to14" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_5" to="9to8" fromLane="0" toLane="1" dir="t" state="M"/>
    <connection from=":9_6" to="9to8" fromLane="0" toLane="1" dir="r" state="M"/>
    <connection from=":9_7" to="9to10" fromLane="0" toLane="1" dir="l" state="M"/>
    <connection from=":9_8" to="9to14" fromLane="0" toLane="1" dir="t" state="M"/>

    <connection from=":1_c0" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w0" to="1to2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6to1" to=":1_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":1_w1" to=":1_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":1_w1" to="1to6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2to1" to=":1_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c0" to=":10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c1" to=":10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_c2" to=":10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w0" to=":10_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":10_w0" to="10to9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="15to10" to=":10_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w1" to=":10_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":10_w1" to="10to15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="11to10" to=":10_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":10_w2" to=":10_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":10_w2" to="10to11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="9to10" to=":10_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_c0" to=":11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_c1" to=":11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_c2" to=":11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_w0" to=":11_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":11_w0" to="11to10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="17to11" to=":11_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_w1" to=":11_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":11_w1" to="11to17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5to11" to=":11_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":11_w2" to=":11_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":11_w2" to="11to5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="10to11" to=":11_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_c0" to=":12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_c1" to=":12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_c2" to=":12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_w0" to=":12_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":12_w0" to="12to6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="18to12" to=":12_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_w1" to=":12_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":12_w1" to="12to18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="13to12" to=":12_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":12_w2" to=":12_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":12_w2" to="12to13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6to12" to=":12_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_c0" to=":13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_c1" to=":13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_c2" to=":13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_c3" to=":13_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_w0" to=":13_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":13_w0" to="13to12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="21to13" to=":13_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_w1" to=":13_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":13_w1" to="13to21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="14to13" to=":13_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_w2" to=":13_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":13_w2" to="13to14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7to13" to=":13_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":13_w3" to=":13_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":13_w3" to="13to7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="12to13" to=":13_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_c0" to=":14_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_c1" to=":14_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_c2" to=":14_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_w0" to=":14_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":14_w0" to="14to13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="15to14" to=":14_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_w1" to=":14_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":14_w1" to="14to15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="9to14" to=":14_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":14_w2" to=":14_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":14_w2" to="14to9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="13to14" to=":14_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_c0" to=":15_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_c1" to=":15_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_c2" to=":15_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_w0" to=":15_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":15_w0" to="15to14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="16to15" to=":15_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_w1" to=":15_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":15_w1" to="15to16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="10to15" to=":15_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":15_w2" to=":15_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":15_w2" to="15to10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="14to15" to=":15_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_c0" to=":16_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_c1" to=":16_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_c2" to=":16_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_w0" to=":16_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":16_w0" to="16to15" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23to16" to=":16_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_w1" to=":16_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":16_w1" to="16to23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="17to16" to=":16_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":16_w2" to=":16_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":16_w2" to="16to17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="15to16" to=":16_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_c0" to=":17_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_c1" to=":17_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_c2" to=":17_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_w0" to=":17_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":17_w0" to="17to16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24to17" to=":17_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_w1" to=":17_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":17_w1" to="17to24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="11to17" to=":17_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":17_w2" to=":17_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":17_w2" to="17to11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="16to17" to=":17_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_c0" to=":18_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_w0" to="18to12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="19to18" to=":18_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":18_w1" to=":18_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":18_w1" to="18to19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="12to18" to=":18_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_c0" to=":19_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_c1" to=":19_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_c2" to=":19_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_w0" to=":19_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":19_w0" to="19to18" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25to19" to=":19_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_w1" to=":19_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":19_w1" to="19to25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="20to19" to=":19_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":19_w2" to=":19_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":19_w2" to="19to20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="18to19" to=":19_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c0" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c1" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_c2" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w0" to=":2_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w0" to="2to1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7to2" to=":2_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w1" to=":2_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w1" to="2to7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3to2" to=":2_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":2_w2" to=":2_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":2_w2" to="2to3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1to2" to=":2_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_c0" to=":20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_c1" to=":20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_c2" to=":20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_w0" to=":20_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":20_w0" to="20to19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="22to20" to=":20_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_w1" to=":20_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":20_w1" to="20to22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="21to20" to=":20_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":20_w2" to=":20_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":20_w2" to="20to21" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="19to20" to=":20_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_c0" to=":21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_w0" to="21to13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="20to21" to=":21_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":21_w1" to=":21_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":21_w1" to="21to20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="13to21" to=":21_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_c0" to=":22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_c1" to=":22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_c2" to=":22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_w0" to=":22_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":22_w0" to="22to26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23to22" to=":22_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_w1" to=":22_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":22_w1" to="22to23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="20to22" to=":22_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":22_w2" to=":22_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":22_w2" to="22to20" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26to22" to=":22_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_c0" to=":23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_c1" to=":23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_c2" to=":23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_w0" to=":23_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":23_w0" to="23to22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24to23" to=":23_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_w1" to=":23_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":23_w1" to="23to24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="16to23" to=":23_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":23_w2" to=":23_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":23_w2" to="23to16" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="22to23" to=":23_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_c0" to=":24_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_c1" to=":24_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_c2" to=":24_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_w0" to=":24_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":24_w0" to="24to27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="17to24" to=":24_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_w1" to=":24_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":24_w1" to="24to17" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="23to24" to=":24_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":24_w2" to=":24_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":24_w2" to="24to23" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="27to24" to=":24_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_c0" to=":25_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_w0" to="25to19" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26to25" to=":25_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":25_w1" to=":25_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":25_w1" to="25to26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="19to25" to=":25_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_c0" to=":26_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_c1" to=":26_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_c2" to=":26_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_w0" to=":26_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26_w0" to="26to25" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="27to26" to=":26_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_w1" to=":26_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26_w1" to="26to27" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="22to26" to=":26_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":26_w2" to=":26_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":26_w2" to="26to22" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="25to26" to=":26_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_c0" to=":27_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_w0" to="27to26" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="24to27" to=":27_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":27_w1" to=":27_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":27_w1" to="27to24" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="26to27" to=":27_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_c0" to=":3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_w0" to="3to2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4to3" to=":3_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":3_w1" to=":3_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":3_w1" to="3to4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2to3" to=":3_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_c0" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w0" to="4to3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="5to4" to=":4_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":4_w1" to=":4_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":4_w1" to="4to5" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="3to4" to=":4_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_c0" to=":5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_w0" to="5to11" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="4to5" to=":5_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":5_w1" to=":5_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":5_w1" to="5to4" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="11to5" to=":5_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c0" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c1" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_c2" to=":6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w0" to=":6_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":6_w0" to="6to1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="12to6" to=":6_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w1" to=":6_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":6_w1" to="6to12" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7to6" to=":6_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":6_w2" to=":6_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":6_w2" to="6to7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="1to6" to=":6_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_c0" to=":7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_c1" to=":7_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_c2" to=":7_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_c3" to=":7_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_w0" to=":7_c3" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":7_w0" to="7to6" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="13to7" to=":7_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_w1" to=":7_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":7_w1" to="7to13" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8to7" to=":7_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_w2" to=":7_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":7_w2" to="7to8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="2to7" to=":7_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":7_w3" to=":7_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":7_w3" to="7to2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="6to7" to=":7_w3" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_c0" to=":8_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w0" to="8to7" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="9to8" to=":8_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":8_w1" to=":8_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":8_w1" to="8to9" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="7to8" to=":8_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_c0" to=":9_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_c1" to=":9_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_c2" to=":9_w2" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_w0" to=":9_c2" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":9_w0" to="9to14" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="10to9" to=":9_w0" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_w1" to=":9_c0" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":9_w1" to="9to10" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="8to9" to=":9_w1" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from=":9_w2" to=":9_c1" fromLane="0" toLane="0" dir="s" state="m"/>
    <connection from=":9_w2" to="9to8" fromLane="0" toLane="0" dir="s" state="M"/>
    <connection from="14to9" to=":9_w2" fromLane="0" toLane="0" dir="s" state="M"/>
</net>
