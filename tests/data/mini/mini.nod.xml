<?xml version="1.0" encoding="UTF-8"?>
<!-- Mini test map: a 100 m square 1-2-3-4 with the diagonal 1-3 (two road loops, so the
     shuttle never needs a U-turn) and a footpath spur 2-5. Map frame in metres. -->
<nodes xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance" xsi:noNamespaceSchemaLocation="http://sumo.dlr.de/xsd/nodes_file.xsd">
    <node id="1" x="50.00" y="50.00"/>
    <node id="2" x="150.00" y="50.00"/>
    <node id="3" x="150.00" y="150.00"/>
    <node id="4" x="50.00" y="150.00"/>
    <node id="5" x="230.00" y="50.00"/>
</nodes>
