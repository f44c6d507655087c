<?xml version="1.0" encoding="UTF-8"?>
<!-- Installed to /usr/share/mime/packages/agrimap.xml: *.agrimap.json is an agrimap project,
     opened by agrimap.desktop. The glob is longer than *.json, so it wins over plain JSON. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-agrimap-project">
    <comment>agrimap project</comment>
    <comment xml:lang="de">agrimap-Projekt</comment>
    <comment xml:lang="zh_CN">agrimap 项目</comment>
    <sub-class-of type="application/json"/>
    <glob pattern="*.agrimap.json" weight="60"/>
    <icon name="agrimap"/>
  </mime-type>
</mime-info>
