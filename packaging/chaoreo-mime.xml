<?xml version="1.0" encoding="UTF-8"?>
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-chaoreo-project">
    <comment>Chaoreo project</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.chaoreo"/>
  </mime-type>
  <mime-type type="application/x-bvh">
    <comment>Biovision hierarchy motion capture</comment>
    <sub-class-of type="text/plain"/>
    <magic><match type="string" offset="0" value="HIERARCHY"/></magic>
    <glob pattern="*.bvh"/>
  </mime-type>
</mime-info>
