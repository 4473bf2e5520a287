<?xml version="1.0"?>
<!-- SPDX-License-Identifier: BSD-3-Clause -->
<!-- redplan tiny mission: one SherpaTT (carries at most two BulkyAgents) must have three BaseCamps at a site 1 km away during [t2,t3]; it can ferry two, come back and ferry the third before t2 (two trips in one gap: outside the layered model's one leg per gap) -->
<mission>
  <name>ferry-three-basecamps</name>
  <description>one SherpaTT (at most two BulkyAgents per trip) ferries three BaseCamps to a site in two trips before t2</description>
  <organization_model>http://www.rock-robotics.org/2015/12/projects/TransTerrA</organization_model>
  <resources>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><maxCardinality>1</maxCardinality></resource>
    <resource><model>http://www.rock-robotics.org/2014/01/om-schema#BaseCamp</model><maxCardinality>3</maxCardinality></resource>
  </resources>
  <constants>
    <location><id>depot</id><x>0</x><y>0</y><z>0</z></location>
    <location><id>site</id><x>1000</x><y>0</y><z>0</z></location>
  </constants>
  <requirements>
    <requirement id="0">
      <spatial-requirement><location><id>depot</id></location></spatial-requirement>
      <temporal-requirement><from>t0</from><to>t1</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#SherpaTT</model><minCardinality>1</minCardinality></resource>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#BaseCamp</model><minCardinality>3</minCardinality></resource>
      </resource-requirement>
    </requirement>
    <requirement id="1">
      <spatial-requirement><location><id>site</id></location></spatial-requirement>
      <temporal-requirement><from>t2</from><to>t3</to></temporal-requirement>
      <resource-requirement>
        <resource><model>http://www.rock-robotics.org/2014/01/om-schema#BaseCamp</model><minCardinality>3</minCardinality></resource>
      </resource-requirement>
    </requirement>
  </requirements>
  <constraints>
    <temporal-constraints>
      <lessThan lval="t1" rval="t2"/>
    </temporal-constraints>
  </constraints>
</mission>
