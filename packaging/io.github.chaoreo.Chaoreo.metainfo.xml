<?xml version="1.0" encoding="UTF-8"?>
<component type="desktop-application">
  <id>io.github.chaoreo.Chaoreo</id>
  <metadata_license>CC0-1.0</metadata_license>
  <project_license>MIT</project_license>
  <name>Chaoreo</name>
  <summary>Choreography editor: dance grammars and chaotic variations</summary>
  <description>
    <p>Chaoreo learns the grammar of a dance genre from motion capture: which orientations each
    joint takes, how it moves between them and how joints move together. It makes chaotic
    variations of a sequence by following a Rössler attractor, marks their abrupt transitions,
    and smooths the ones you pick with a search through the learned grammar, so the in-between
    motion is new yet in the style of the corpus.</p>
  </description>
  <launchable type="desktop-id">io.github.chaoreo.Chaoreo.desktop</launchable>
  <provides><binary>chaoreo</binary><binary>chaoreo-cli</binary></provides>
  <categories><category>Graphics</category><category>3DGraphics</category></categories>
  <content_rating type="oars-1.1"/>
  <releases><release version="@PROJECT_VERSION@" date="2026-12-13"/></releases>
</component>
