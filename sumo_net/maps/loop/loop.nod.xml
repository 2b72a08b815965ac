<?xml version="1.0" encoding="UTF-8"?>
<!-- Three junctions of an equilateral triangle: every link is 100 m after junction trimming. -->
<nodes>
    <node id="1" x="100.00" y="100.00"/>
    <node id="2" x="218.02" y="100.00"/>
    <node id="3" x="159.01" y="202.21"/>
</nodes>
