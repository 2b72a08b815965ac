<?xml version="1.0" encoding="UTF-8"?>
<!-- Five two-way roads (edges AtoB and BtoA: one road lane without pedestrians plus a 2 m
     sidewalk as lane 0) and one pedestrian-only footpath 2-5 (walked both ways, not drivable). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="1to2" from="1" to="2" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="2to1" from="2" to="1" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="2to3" from="2" to="3" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="3to2" from="3" to="2" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="3to4" from="3" to="4" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="4to3" from="4" to="3" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="4to1" from="4" to="1" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="1to4" from="1" to="4" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="1to3" from="1" to="3" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="3to1" from="3" to="1" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="2to5" from="2" to="5" numLanes="1" speed="1.50" width="3.00" allow="pedestrian"/>
</edges>
