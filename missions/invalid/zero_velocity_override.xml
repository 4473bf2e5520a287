<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan invalid mission: an override gives a mobile agent type the nominal velocity 0 -->
<!-- expect-error: line 9: mobile agent type SherpaTT gets nominalVelocity = 0 from this override -->
<mission>
  <name>zero_velocity_override</name>
  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>
  <overrides>
    <override><subject>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</subject><property>http://www.rock-robotics.org/2014/01/om-schema#nominalVelocity</property><value>0</value></override>
  </overrides>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><maxCardinality>1</maxCardinality></resource>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><maxCardinality>2</maxCardinality></resource>
  </resources>
  <constants>
    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>
    <location><id>site</id><x>500</x><y>0</y><z>0</z></location>
  </constants>
  <requirements>
    <requirement id="0">
      <spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><minCardinality>1</minCardinality></resource>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><minCardinality>2</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="1">
      <spatial-requirement><location><id>site</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#Payload</model><minCardinality>1</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t1" rval="t2"/>
    </temporal-constraints>
  </constraints>
</mission>
