<?xml version="1.0" encoding="UTF-8"?>
<WellboreGeometry xmlns="http://www.energistics.org/energyml/data/witsmlv2" xmlns:eml="http://www.energistics.org/energyml/data/commonv2" schemaVersion="2.1" uuid="0b9e132c-ea0c-4b67-bacb-9dc6f025e243">
  <eml:Citation><eml:Title>Ullrigg U3 wellbore geometry</eml:Title><eml:Originator>drillstring tests/data</eml:Originator><eml:Creation>2026-01-01T00:00:00Z</eml:Creation><eml:Format>derive_witsml.py</eml:Format><eml:Description>OSDC Trajectory repo ModelTest/TestData/Ullrigg/Interpolation-U3-Architecture.json, innermost string, MD below RTE</eml:Description></eml:Citation>
  <WellboreGeometrySection uid="riser">
    <eml:MdInterval><eml:MdMin>0.0000</eml:MdMin><eml:MdMax>8.2500</eml:MdMax><eml:Uom>m</eml:Uom><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType></eml:Datum></eml:MdInterval>
    <TypeHoleCasing>riser</TypeHoleCasing>
    <IdSection uom="m">0.24790399999999999</IdSection>
    <OdSection uom="m">0.27305</OdSection>
  </WellboreGeometrySection>
  <WellboreGeometrySection uid="casing-0">
    <eml:MdInterval><eml:MdMin>8.2500</eml:MdMin><eml:MdMax>122.7000</eml:MdMax><eml:Uom>m</eml:Uom><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType></eml:Datum></eml:MdInterval>
    <TypeHoleCasing>casing</TypeHoleCasing>
    <IdSection uom="m">0.24790399999999999</IdSection>
    <OdSection uom="m">0.27305</OdSection>
  </WellboreGeometrySection>
  <WellboreGeometrySection uid="casing-1">
    <eml:MdInterval><eml:MdMin>122.7000</eml:MdMin><eml:MdMax>240.7000</eml:MdMax><eml:Uom>m</eml:Uom><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType></eml:Datum></eml:MdInterval>
    <TypeHoleCasing>casing</TypeHoleCasing>
    <IdSection uom="m">0.22047199999999997</IdSection>
    <OdSection uom="m">0.244475</OdSection>
  </WellboreGeometrySection>
  <WellboreGeometrySection uid="casing-2">
    <eml:MdInterval><eml:MdMin>240.7000</eml:MdMin><eml:MdMax>596.0000</eml:MdMax><eml:Uom>m</eml:Uom><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType></eml:Datum></eml:MdInterval>
    <TypeHoleCasing>casing</TypeHoleCasing>
    <IdSection uom="m">0.21691599999999997</IdSection>
    <OdSection uom="m">0.244475</OdSection>
  </WellboreGeometrySection>
  <WellboreGeometrySection uid="casing-3">
    <eml:MdInterval><eml:MdMin>596.0000</eml:MdMin><eml:MdMax>796.0000</eml:MdMax><eml:Uom>m</eml:Uom><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType></eml:Datum></eml:MdInterval>
    <TypeHoleCasing>casing</TypeHoleCasing>
    <IdSection uom="m">0.21691599999999997</IdSection>
    <OdSection uom="m">0.24434799999999998</OdSection>
  </WellboreGeometrySection>
  <WellboreGeometrySection uid="open-hole-0">
    <eml:MdInterval><eml:MdMin>796.0000</eml:MdMin><eml:MdMax>1115.0000</eml:MdMax><eml:Uom>m</eml:Uom><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType></eml:Datum></eml:MdInterval>
    <TypeHoleCasing>open hole</TypeHoleCasing>
    <IdSection uom="m">0.2159</IdSection>
  </WellboreGeometrySection>
</WellboreGeometry>
