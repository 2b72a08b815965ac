<?xml version="1.0" encoding="UTF-8"?>
<!-- Campus pedestrian network after the paper's MIT campus graph (Fig. 6):
     27 junctions, 37 two-way roads with sidewalks. Map frame in metres. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="1" x="60.00" y="60.00"/>
    <node id="2" x="230.00" y="60.00"/>
    <node id="3" x="400.00" y="60.00"/>
    <node id="4" x="590.00" y="60.00"/>
    <node id="5" x="800.00" y="60.00"/>
    <node id="6" x="60.00" y="210.00"/>
    <node id="7" x="230.00" y="210.00"/>
    <node id="8" x="400.00" y="200.00"/>
    <node id="9" x="440.00" y="232.00"/>
    <node id="10" x="590.00" y="210.00"/>
    <node id="11" x="636.00" y="236.00"/>
    <node id="12" x="60.00" y="360.00"/>
    <node id="13" x="230.00" y="360.00"/>
    <node id="14" x="400.00" y="360.00"/>
    <node id="15" x="590.00" y="360.00"/>
    <node id="16" x="634.00" y="390.00"/>
    <node id="17" x="800.00" y="370.00"/>
    <node id="18" x="60.00" y="510.00"/>
    <node id="19" x="230.00" y="510.00"/>
    <node id="20" x="380.00" y="510.00"/>
    <node id="21" x="266.00" y="397.00"/>
    <node id="22" x="492.00" y="510.00"/>
    <node id="23" x="642.00" y="442.00"/>
    <node id="24" x="800.00" y="520.00"/>
    <node id="25" x="260.00" y="640.00"/>
    <node id="26" x="490.00" y="660.00"/>
    <node id="27" x="690.00" y="640.00"/>
</nodes>
