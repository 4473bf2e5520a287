<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan tiny mission: two SherpaTT and three Payloads over three locations, four requirements (solvable; several legs) -->
<mission>
  <name>relay-three-sites</name>
  <description>two SherpaTT and three Payloads over three locations, four requirements (solvable; several legs)</description>
  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><maxCardinality>2</maxCardinality></resource>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><maxCardinality>3</maxCardinality></resource>
  </resources>
  <constants>
    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>
    <location><id>siteA</id><x>1500</x><y>0</y><z>0</z></location>
    <location><id>siteB</id><x>0</x><y>1200</y><z>0</z></location>
  </constants>
  <requirements>
    <requirement id="0">
      <spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><minCardinality>2</minCardinality></resource>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><minCardinality>3</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="1">
      <spatial-requirement><location><id>siteA</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><minCardinality>2</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="2">
      <spatial-requirement><location><id>siteB</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t4</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="3">
      <spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t5</from><to>t6</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><minCardinality>2</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t1" rval="t2"/>
      <lessThan lval="t3" rval="t4"/>
      <lessThan lval="t4" rval="t5"/>
    </temporal-constraints>
  </constraints>
</mission>
