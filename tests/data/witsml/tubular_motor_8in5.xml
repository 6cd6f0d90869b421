<?xml version="1.0" encoding="UTF-8"?>
<Tubular xmlns="http://www.energistics.org/energyml/data/witsmlv2" xmlns:eml="http://www.energistics.org/energyml/data/commonv2" schemaVersion="2.1" uuid="0b9e132c-ea0c-4b67-bacb-9dc6f025e245">
  <eml:Citation><eml:Title>8 1/2 in motor drilling string</eml:Title><eml:Originator>drillstring tests/data</eml:Originator><eml:Creation>2026-01-01T00:00:00Z</eml:Creation><eml:Format>derive_witsml.py</eml:Format><eml:Description>constructed from API nominal sizes, not a real well's string</eml:Description></eml:Citation>
  <TypeTubularAssy>drilling</TypeTubularAssy>
  <TubularComponent uid="dp">
    <TypeTubularComponent>drill pipe</TypeTubularComponent>
    <Sequence>1</Sequence>
    <Id uom="in">4.276</Id>
    <Od uom="in">5.0</Od>
    <Len uom="ft">2953.0</Len>
    <WtPerLen uom="lbm/ft">22.6</WtPerLen>
  </TubularComponent>
  <TubularComponent uid="hwdp">
    <TypeTubularComponent>heavy weight drill pipe</TypeTubularComponent>
    <Sequence>2</Sequence>
    <Id uom="in">3.0</Id>
    <Od uom="in">5.0</Od>
    <Len uom="ft">279.0</Len>
    <WtPerLen uom="lbm/ft">49.3</WtPerLen>
  </TubularComponent>
  <TubularComponent uid="jar">
    <TypeTubularComponent>jar</TypeTubularComponent>
    <Sequence>3</Sequence>
    <Id uom="in">2.75</Id>
    <Od uom="in">6.5</Od>
    <Len uom="ft">32.0</Len>
    <WtPerLen uom="lbm/ft">91.0</WtPerLen>
  </TubularComponent>
  <TubularComponent uid="dc">
    <TypeTubularComponent>drill collar</TypeTubularComponent>
    <Sequence>4</Sequence>
    <Id uom="in">2.8125</Id>
    <Od uom="in">6.5</Od>
    <Len uom="ft">244.0</Len>
    <WtPerLen uom="lbm/ft">91.0</WtPerLen>
  </TubularComponent>
  <TubularComponent uid="stab">
    <TypeTubularComponent>stabilizer</TypeTubularComponent>
    <Sequence>5</Sequence>
    <Id uom="in">2.8125</Id>
    <Od uom="in">6.5</Od>
    <Len uom="ft">6.0</Len>
    <WtPerLen uom="lbm/ft">91.0</WtPerLen>
    <Stabilizer><OdBladeMx uom="in">8.375</OdBladeMx></Stabilizer>
  </TubularComponent>
  <TubularComponent uid="dc2">
    <TypeTubularComponent>drill collar</TypeTubularComponent>
    <Sequence>6</Sequence>
    <Id uom="in">2.8125</Id>
    <Od uom="in">6.5</Od>
    <Len uom="ft">30.0</Len>
    <WtPerLen uom="lbm/ft">91.0</WtPerLen>
  </TubularComponent>
  <TubularComponent uid="pdm">
    <TypeTubularComponent>motor</TypeTubularComponent>
    <Sequence>7</Sequence>
    <Id uom="in">3.5</Id>
    <Od uom="in">6.75</Od>
    <Len uom="ft">26.0</Len>
    <WtPerLen uom="lbm/ft">100.0</WtPerLen>
  </TubularComponent>
  <TubularComponent uid="bit">
    <TypeTubularComponent>bit PDC fixed cutter</TypeTubularComponent>
    <Sequence>8</Sequence>
    <Od uom="in">8.5</Od>
    <Len uom="ft">1.0</Len>
  </TubularComponent>
</Tubular>
