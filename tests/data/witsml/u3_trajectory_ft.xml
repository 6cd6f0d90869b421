<?xml version="1.0" encoding="UTF-8"?>
<Trajectory xmlns="http://www.energistics.org/energyml/data/witsmlv2" xmlns:eml="http://www.energistics.org/energyml/data/commonv2" schemaVersion="2.1" uuid="9ac48b0f-61bd-46de-a6ae-3ba26ff8f8d8">
  <eml:Citation><eml:Title>Ullrigg U3 survey</eml:Title><eml:Originator>drillstring tests/data</eml:Originator><eml:Creation>2026-01-01T00:00:00Z</eml:Creation><eml:Format>derive_witsml.py</eml:Format><eml:Description>OSDC Trajectory repo Wellbores/U3-Calc.txt, MD in ft</eml:Description></eml:Citation>
  <TrajectoryStation uid="stn-0">
    <eml:Md><eml:MeasuredDepth uom="ft">0.0000</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>tie in point</TypeTrajStation>
    <Incl uom="dega">0.000</Incl>
    <Azi uom="dega">0.000</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-1">
    <eml:Md><eml:MeasuredDepth uom="ft">164.0420</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">1.710</Incl>
    <Azi uom="dega">169.950</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-2">
    <eml:Md><eml:MeasuredDepth uom="ft">328.0840</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">4.410</Incl>
    <Azi uom="dega">169.430</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-3">
    <eml:Md><eml:MeasuredDepth uom="ft">492.1260</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">7.150</Incl>
    <Azi uom="dega">165.950</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-4">
    <eml:Md><eml:MeasuredDepth uom="ft">656.1680</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">8.350</Incl>
    <Azi uom="dega">166.210</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-5">
    <eml:Md><eml:MeasuredDepth uom="ft">820.2100</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">8.750</Incl>
    <Azi uom="dega">166.970</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-6">
    <eml:Md><eml:MeasuredDepth uom="ft">984.2520</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">8.740</Incl>
    <Azi uom="dega">168.220</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-7">
    <eml:Md><eml:MeasuredDepth uom="ft">1148.2940</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">10.680</Incl>
    <Azi uom="dega">168.210</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-8">
    <eml:Md><eml:MeasuredDepth uom="ft">1312.3360</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">15.770</Incl>
    <Azi uom="dega">170.540</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-9">
    <eml:Md><eml:MeasuredDepth uom="ft">1476.3780</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">20.320</Incl>
    <Azi uom="dega">169.070</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-10">
    <eml:Md><eml:MeasuredDepth uom="ft">1640.4199</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">22.900</Incl>
    <Azi uom="dega">166.500</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-11">
    <eml:Md><eml:MeasuredDepth uom="ft">1804.4619</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">22.190</Incl>
    <Azi uom="dega">168.200</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-12">
    <eml:Md><eml:MeasuredDepth uom="ft">1968.5039</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">21.950</Incl>
    <Azi uom="dega">170.030</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-13">
    <eml:Md><eml:MeasuredDepth uom="ft">2132.5459</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">22.150</Incl>
    <Azi uom="dega">170.180</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-14">
    <eml:Md><eml:MeasuredDepth uom="ft">2296.5879</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">22.280</Incl>
    <Azi uom="dega">170.900</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-15">
    <eml:Md><eml:MeasuredDepth uom="ft">2460.6299</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">23.400</Incl>
    <Azi uom="dega">173.420</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-16">
    <eml:Md><eml:MeasuredDepth uom="ft">2624.6719</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">23.700</Incl>
    <Azi uom="dega">174.700</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-17">
    <eml:Md><eml:MeasuredDepth uom="ft">2998.6877</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">18.200</Incl>
    <Azi uom="dega">175.000</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-18">
    <eml:Md><eml:MeasuredDepth uom="ft">3231.6273</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">17.500</Incl>
    <Azi uom="dega">178.000</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-19">
    <eml:Md><eml:MeasuredDepth uom="ft">3297.2441</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">17.500</Incl>
    <Azi uom="dega">180.000</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-20">
    <eml:Md><eml:MeasuredDepth uom="ft">3353.0184</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">16.500</Incl>
    <Azi uom="dega">179.000</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-21">
    <eml:Md><eml:MeasuredDepth uom="ft">3448.1627</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">16.300</Incl>
    <Azi uom="dega">171.000</Azi>
  </TrajectoryStation>
  <TrajectoryStation uid="stn-22">
    <eml:Md><eml:MeasuredDepth uom="ft">3549.8688</eml:MeasuredDepth><eml:Datum><eml:Uuid>00000000-0000-0000-0000-000000000001</eml:Uuid><eml:QualifiedType>eml23.WellboreDatum</eml:QualifiedType><eml:Title>RTE</eml:Title></eml:Datum></eml:Md>
    <TypeTrajStation>magnetic MWD</TypeTrajStation>
    <Incl uom="dega">20.500</Incl>
    <Azi uom="dega">167.000</Azi>
  </TrajectoryStation>
</Trajectory>
