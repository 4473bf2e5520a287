<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan tiny mission: one SherpaTT and one Payload keep watch at the depot during [t2,t3] after the start interval; one location, so no plan has a leg and the layered model is exact (status optimal) -->
<mission>
  <name>stationary-watch</name>
  <description>one SherpaTT and one Payload stay at the depot; nothing has to move (the layered model is exact here)</description>
  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><maxCardinality>1</maxCardinality></resource>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><maxCardinality>1</maxCardinality></resource>
  </resources>
  <constants>
    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>
  </constants>
  <requirements>
    <requirement id="0">
      <spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><minCardinality>1</minCardinality></resource>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="1">
      <spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><minCardinality>1</minCardinality></resource>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t1" rval="t2"/>
      <duration min="600"><from>t2</from><to>t3</to></duration>
    </temporal-constraints>
  </constraints>
</mission>
