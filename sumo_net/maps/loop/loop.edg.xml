<?xml version="1.0" encoding="UTF-8"?>
<!-- Two-way roads with 2 m sidewalks; the shuttle circles the triangle. -->
<edges>
    <edge id="1to2" from="1" to="2" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="2to1" from="2" to="1" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="2to3" from="2" to="3" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="3to2" from="3" to="2" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="3to1" from="3" to="1" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="1to3" from="1" to="3" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
</edges>
