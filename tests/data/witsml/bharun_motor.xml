<?xml version="1.0" encoding="UTF-8"?>
<BhaRun xmlns="http://www.energistics.org/energyml/data/witsmlv2" xmlns:eml="http://www.energistics.org/energyml/data/commonv2" schemaVersion="2.1" uuid="5d1f0a3e-2c47-4b8e-9f61-3a7c0e9b2d14">
  <eml:Citation><eml:Title>U3 run 1: 8 1/2 in motor BHA</eml:Title><eml:Originator>drillstring tests/data</eml:Originator><eml:Creation>2026-01-01T00:00:00Z</eml:Creation><eml:Format>derive_witsml.py</eml:Format><eml:Description>constructed: a run of the motor string in tubular_motor_8in5.xml</eml:Description></eml:Citation>
  <NumStringRun>1</NumStringRun>
  <Wellbore><eml:Uuid>00000000-0000-0000-0000-000000000002</eml:Uuid><eml:QualifiedType>witsml21.Wellbore</eml:QualifiedType><eml:Title>U3</eml:Title></Wellbore>
  <Tubular><eml:Uuid>0b9e132c-ea0c-4b67-bacb-9dc6f025e245</eml:Uuid><eml:QualifiedType>witsml21.Tubular</eml:QualifiedType><eml:Title>8 1/2 in motor drilling string</eml:Title></Tubular>
</BhaRun>
