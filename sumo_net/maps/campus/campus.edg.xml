<?xml version="1.0" encoding="UTF-8"?>
<!-- Every path is a two-way road: edges AtoB and BtoA, one road lane each
     (no pedestrians) plus a 2 m sidewalk (lane 0). -->
<edges xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/edges_file.xsd">
    <edge id="1to2" from="1" to="2" numLanes="1" speed="8.00" sidewalkWidth="2.00" shape="60.00,60.00 110.00,40.00 175.00,38.00 230.00,60.00"/>
    <edge id="2to1" from="2" to="1" numLanes="1" speed="8.00" sidewalkWidth="2.00" shape="230.00,60.00 175.00,38.00 110.00,40.00 60.00,60.00"/>
    <edge id="2to3" from="2" to="3" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="3to2" from="3" to="2" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="3to4" from="3" to="4" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="4to3" from="4" to="3" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="4to5" from="4" to="5" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="5to4" from="5" to="4" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="1to6" from="1" to="6" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="6to1" from="6" to="1" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="2to7" from="2" to="7" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="7to2" from="7" to="2" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="7to13" from="7" to="13" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="13to7" from="13" to="7" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="5to11" from="5" to="11" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="11to5" from="11" to="5" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="6to7" from="6" to="7" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="7to6" from="7" to="6" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="7to8" from="7" to="8" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="8to7" from="8" to="7" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="8to9" from="8" to="9" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="9to8" from="9" to="8" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="9to10" from="9" to="10" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="10to9" from="10" to="9" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="10to11" from="10" to="11" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="11to10" from="11" to="10" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="6to12" from="6" to="12" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="12to6" from="12" to="6" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="9to14" from="9" to="14" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="14to9" from="14" to="9" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="10to15" from="10" to="15" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="15to10" from="15" to="10" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="11to17" from="11" to="17" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="17to11" from="17" to="11" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="12to13" from="12" to="13" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="13to12" from="13" to="12" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="13to14" from="13" to="14" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="14to13" from="14" to="13" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="14to15" from="14" to="15" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="15to14" from="15" to="14" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="15to16" from="15" to="16" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="16to15" from="16" to="15" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="16to17" from="16" to="17" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="17to16" from="17" to="16" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="12to18" from="12" to="18" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="18to12" from="18" to="12" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="13to21" from="13" to="21" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="21to13" from="21" to="13" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="20to21" from="20" to="21" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="21to20" from="21" to="20" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="16to23" from="16" to="23" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="23to16" from="23" to="16" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="17to24" from="17" to="24" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="24to17" from="24" to="17" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="18to19" from="18" to="19" numLanes="1" speed="8.00" sidewalkWidth="2.00" shape="60.00,510.00 110.00,530.00 170.00,532.00 230.00,510.00"/>
    <edge id="19to18" from="19" to="18" numLanes="1" speed="8.00" sidewalkWidth="2.00" shape="230.00,510.00 170.00,532.00 110.00,530.00 60.00,510.00"/>
    <edge id="19to20" from="19" to="20" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="20to19" from="20" to="19" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="20to22" from="20" to="22" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="22to20" from="22" to="20" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="22to23" from="22" to="23" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="23to22" from="23" to="22" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="23to24" from="23" to="24" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="24to23" from="24" to="23" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="19to25" from="19" to="25" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="25to19" from="25" to="19" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="22to26" from="22" to="26" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="26to22" from="26" to="22" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="24to27" from="24" to="27" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="27to24" from="27" to="24" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="25to26" from="25" to="26" numLanes="1" speed="8.00" sidewalkWidth="2.00" shape="260.00,640.00 320.00,660.00 380.00,668.00 440.00,668.00 490.00,660.00"/>
    <edge id="26to25" from="26" to="25" numLanes="1" speed="8.00" sidewalkWidth="2.00" shape="490.00,660.00 440.00,668.00 380.00,668.00 320.00,660.00 260.00,640.00"/>
    <edge id="26to27" from="26" to="27" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
    <edge id="27to26" from="27" to="26" numLanes="1" speed="8.00" sidewalkWidth="2.00"/>
</edges>
