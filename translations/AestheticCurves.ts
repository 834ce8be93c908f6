<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1">
<context>
    <name>Aesthetic</name>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_commands.py" line="17"/>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="41"/>
        <location filename="../freecad_aesthetic/gui/comb_viewprovider.py" line="50"/>
        <source>Curvature comb</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_commands.py" line="29"/>
        <source>Curvature comb: {}, {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_commands.py" line="30"/>
        <source>{} teeth</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="124"/>
        <source>; {} skipped (see the Report view)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="27"/>
        <source>&lt;b&gt;Colour&lt;/b&gt;: hue from α (blue α → −∞, green, red α → +∞); light where |κ| increases, saturated where it decreases; grey where undefined.&lt;br&gt;&lt;b&gt;Marks&lt;/b&gt;: black ● max |κ|, black ■ min |κ|, magenta ● inflection.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="44"/>
        <source>Auto scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="45"/>
        <source>The tallest tooth is a fifth of the edges&apos; size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="50"/>
        <source>Tooth length per unit of the mode&apos;s quantity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="54"/>
        <source>Teeth up to 10x shorter or longer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="56"/>
        <source>Flip side</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="57"/>
        <source>Teeth towards the centre of curvature (the concave side)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="71"/>
        <source>Refine</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="72"/>
        <source>More teeth where the curvature changes fast</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="74"/>
        <source>Envelope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="75"/>
        <source>The curve through the tooth tips</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="76"/>
        <source>Markers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="77"/>
        <source>Marks at the curvature extrema and inflections</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="82"/>
        <source>Scale</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="83"/>
        <source>Mode</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="84"/>
        <source>Density</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="85"/>
        <source>Per span</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="86"/>
        <source>Spacing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_panel.py" line="88"/>
        <source>Colouring</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="46"/>
        <source>{}: nothing was made (see the Report view)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="92"/>
        <source>{}: nothing selected. Select edges in the 3D view or objects in the tree.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="98"/>
        <source>{}: skipped {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="100"/>
        <source>{}: no edges in the selection ({}).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="115"/>
        <source>{}: nothing was made (see the Report view).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="163"/>
        <source>Analyze curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="167"/>
        <source>Analyze curvature: nothing selected. Select edges in the 3D view or objects in the tree.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="224"/>
        <source>Analyze curvature: {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="226"/>
        <source>Analyze curvature: nothing to analyse. {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="227"/>
        <source>The selection has no edges.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="230"/>
        <source>Analyze curvature: drawing the plots</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="232"/>
        <source>Analyze curvature: drawing the plots of {} curve(s)...</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="238"/>
        <source>Analyze curvature: {} edge(s), {} extremum(a), {} inflection(s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="240"/>
        <source>; {} chain(s) of edges plotted as one curve each</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="327"/>
        <source>Clear analysis: removed the analysis from {} view(s)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/lac_commands.py" line="39"/>
        <location filename="../freecad_aesthetic/gui/lac_commands.py" line="50"/>
        <location filename="../freecad_aesthetic/gui/lac_panel.py" line="79"/>
        <source>LAC segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/lac_panel.py" line="37"/>
        <source>Admissible α: none (no LAC segment fits this data for any α)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/lac_panel.py" line="41"/>
        <source>Admissible α for this data: {} … {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_panel.py" line="96"/>
        <source>Automatic α (fitted)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_panel.py" line="97"/>
        <source>Fit α too; otherwise the fit keeps the α set below</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_panel.py" line="102"/>
        <location filename="../freecad_aesthetic/gui/lac_panel.py" line="83"/>
        <source>α (LCG slope)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="36"/>
        <source>source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="38"/>
        <source>faired</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="46"/>
        <source>curvature extrema {} → {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="66"/>
        <source>The largest distance the faired curve may have from the source</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="68"/>
        <source>Tolerance</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="70"/>
        <source>Automatic extrema</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="71"/>
        <source>Keep the significant curvature extrema (those the curve cannot lose within the tolerance) and remove the rest</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="76"/>
        <source>Interior curvature extrema wanted (0: monotone curvature)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="79"/>
        <source>Extrema</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="83"/>
        <source>What is kept of the source&apos;s ends exactly: G0 points, G1 and tangents, G2 and curvatures (the joins with its neighbours)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="86"/>
        <source>Keep ends</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="88"/>
        <source>Pull toward α</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="89"/>
        <source>Pull each monotone piece toward a log-aesthetic curve of this LCG slope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="103"/>
        <location filename="../freecad_aesthetic/gui/fit_panel.py" line="107"/>
        <source>Replace</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="104"/>
        <source>Put the faired curve in place of the source edge (its ends kept as chosen, so the joins with its neighbours stay) and close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="154"/>
        <source>&lt;b&gt;Faired.&lt;/b&gt; </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="155"/>
        <source>&lt;b&gt;Not faired:&lt;/b&gt; </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="157"/>
        <source>Curvature extrema: {} → {}; deviation {} (tolerance {})</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="162"/>
        <source>A tolerance of {} would allow it</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="179"/>
        <source>Fair curve: nothing replaced: {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="181"/>
        <source>Fair curve: {} replaced by {} (ends kept {})</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_panel.py" line="108"/>
        <source>Put the LAC in place of the source piece (between its ends, with its end tangents: G1 with its neighbours where that is possible) and close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_panel.py" line="147"/>
        <source>&lt;b&gt;Fitted.&lt;/b&gt; </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_panel.py" line="148"/>
        <source>&lt;b&gt;No fit:&lt;/b&gt; </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_panel.py" line="149"/>
        <source>Deviation: max {}, RMS {} over {} points</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_panel.py" line="166"/>
        <source>Fit LAC: nothing replaced: {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_panel.py" line="169"/>
        <source>Fit LAC: {} replaced by {}: {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/lac_panel.py" line="126"/>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="326"/>
        <source>feasible</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/lac_panel.py" line="126"/>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="326"/>
        <source>no segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/lac_panel.py" line="124"/>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="324"/>
        <source>&lt;b&gt;Feasible.&lt;/b&gt; </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/lac_panel.py" line="125"/>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="325"/>
        <source>&lt;b&gt;No segment:&lt;/b&gt; </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/panel.py" line="35"/>
        <source>&lt;b&gt;Marks&lt;/b&gt; (3D view and plots): black ● max |κ|, black ■ min |κ|, magenta ● inflection, magenta ■ curvature jump.&lt;br&gt;&lt;b&gt;Colour&lt;/b&gt;: hue from α (blue α → −∞, green, red α → +∞); light where |κ| increases, saturated where it decreases; grey where α is undefined (lines, arcs).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/panel.py" line="44"/>
        <source>Curvature analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/panel.py" line="67"/>
        <source>Pick the edges to plot and to read in full below (Ctrl or Shift for several)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/panel.py" line="78"/>
        <source>Clear analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/panel.py" line="79"/>
        <source>Remove the painted curves and markers from the 3D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/panel.py" line="82"/>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="411"/>
        <source>Close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/panel.py" line="130"/>
        <source>Pick edges in the list to plot them.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/requirements.py" line="9"/>
        <source>install it with the Addon Manager (which installs a workbench&apos;s Python dependencies), with `pip install {package}` for FreeCAD&apos;s Python, or from your distribution (python3-{package} on Debian and Ubuntu)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/requirements.py" line="31"/>
        <source>{} needs the Python package {}: </source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_commands.py" line="99"/>
        <location filename="../freecad_aesthetic/gui/tcubic_commands.py" line="194"/>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="246"/>
        <source>T-cubic segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="110"/>
        <location filename="../freecad_aesthetic/gui/fairing_commands.py" line="64"/>
        <location filename="../freecad_aesthetic/gui/fit_commands.py" line="72"/>
        <location filename="../freecad_aesthetic/gui/tcubic_commands.py" line="116"/>
        <source>{}: {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_commands.py" line="126"/>
        <source>{}: the segment could not be made (see the Report view)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_commands.py" line="130"/>
        <source>From {} to {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_commands.py" line="155"/>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="383"/>
        <source>T-cubic maps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/panel_viewprovider.py" line="47"/>
        <source>{}: close the open task panel first.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_commands.py" line="188"/>
        <source>Edit {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="38"/>
        <source>(The plot needs the Python package matplotlib: install it with the Addon Manager or pip.)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="61"/>
        <source>Colour: hue from α (blue α → −∞ next to a curvature maximum, green α ≈ 0.5, red α → +∞ next to a minimum); light where |κ| increases with t, saturated where it decreases.  Black: the curvature extrema (a segment must not cross one).</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="227"/>
        <source>Reverse start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="228"/>
        <source>Reverse end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="229"/>
        <source>Flip the tangent at the start</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="230"/>
        <source>Flip the tangent at the end</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="250"/>
        <source>a (stretch)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="252"/>
        <source>c (shear)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="255"/>
        <source>Auto (straightest LCG)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="256"/>
        <source>Search a and c for the smallest spread of alpha along the segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="398"/>
        <source>Left map: c =</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="401"/>
        <source>Right map: a =</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="404"/>
        <source>Curves (fig. 4)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_panel.py" line="405"/>
        <source>The curves for a = {} at the left map&apos;s c, painted in the maps&apos; colours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_commands.py" line="18"/>
        <source>Check continuity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_commands.py" line="29"/>
        <source>Check continuity: {}, {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="27"/>
        <source>Position</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="29"/>
        <source>Angle</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="30"/>
        <source>Curvature jump</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="32"/>
        <source>dκ/ds jump</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="34"/>
        <source>Join</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="34"/>
        <source>Class</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="35"/>
        <source>Gap (mm)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="35"/>
        <source>Angle (°)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="36"/>
        <source>Δκ (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="36"/>
        <source>Δκ′ (%)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="37"/>
        <source>gap</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="38"/>
        <source>G0 corner</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="39"/>
        <source>G1 tangent</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="40"/>
        <source>G2 curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="41"/>
        <source>G3 curvature rate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="42"/>
        <source>junction of 3+ edges</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="55"/>
        <location filename="../freecad_aesthetic/gui/continuity_viewprovider.py" line="50"/>
        <source>Continuity check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="76"/>
        <source>Class labels in the 3D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="92"/>
        <source>Pick a join to select it in the 3D view</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="128"/>
        <source>No joins: {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="193"/>
        <source>Joins</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="200"/>
        <source>No joins: the edges do not meet.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="201"/>
        <source>1 join: {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_panel.py" line="202"/>
        <source>{} joins: {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_commands.py" line="38"/>
        <location filename="../freecad_aesthetic/gui/blend_commands.py" line="48"/>
        <location filename="../freecad_aesthetic/gui/blend_panel.py" line="64"/>
        <source>G2 blend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_panel.py" line="27"/>
        <source>Admissible α: none (no blend fits this data)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_panel.py" line="28"/>
        <source>Admissible α for this data: {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_panel.py" line="40"/>
        <source>blend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_panel.py" line="41"/>
        <source>start edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_panel.py" line="42"/>
        <source>end edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_panel.py" line="66"/>
        <source>Continuity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_panel.py" line="70"/>
        <source>Automatic α</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_panel.py" line="71"/>
        <source>G2: the α whose blend has the smallest jump of dκ/ds at the junction (none: one LAC)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_panel.py" line="119"/>
        <source>junction</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_panel.py" line="121"/>
        <source>Curvature with the neighbours</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_commands.py" line="28"/>
        <source>pick one edge (or one points object, or a wire of measured points)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_commands.py" line="35"/>
        <source>{} is not an edge: pick an edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_commands.py" line="42"/>
        <source>the points of {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_commands.py" line="66"/>
        <location filename="../freecad_aesthetic/gui/fit_panel.py" line="93"/>
        <source>Fit LAC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_commands.py" line="31"/>
        <source>pick one edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_commands.py" line="57"/>
        <location filename="../freecad_aesthetic/gui/fairing_panel.py" line="58"/>
        <source>Fair curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_commands.py" line="73"/>
        <location filename="../freecad_aesthetic/gui/fit_commands.py" line="79"/>
        <source>Source: {}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_commands.py" line="104"/>
        <source>faired curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_commands.py" line="105"/>
        <source>LAC fit</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Aesthetic_AnalyzeCurvature</name>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="297"/>
        <source>Analyze curvature</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="298"/>
        <source>Curvature extrema, inflections, monotone pieces and their logarithmic curvature graph (slope alpha) of the selected edges, or of all edges of the selected objects</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Aesthetic_Blend</name>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_commands.py" line="19"/>
        <source>G2 blend</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/blend_commands.py" line="20"/>
        <source>A curvature-continuous (G2) blend between two selected edge ends: two log-aesthetic pieces of one slope alpha, each with monotone curvature, that meet the edges&apos; position, tangent and curvature; pick two vertices, or two edges (their nearest ends)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Aesthetic_CheckContinuity</name>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_commands.py" line="39"/>
        <source>Check continuity</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/continuity_commands.py" line="40"/>
        <source>The continuity (gap, G0, G1, G2, G3) at every join of the selected edges or objects, as a check that follows them: a coloured mark at each join and a table of gaps, angles and curvature jumps</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Aesthetic_ClearAnalysis</name>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="315"/>
        <source>Clear analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/commands.py" line="316"/>
        <source>Remove the painted curves, feature markers and read-out marks from the 3D views</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Aesthetic_CurvatureComb</name>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_commands.py" line="39"/>
        <source>Curvature comb</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/comb_commands.py" line="40"/>
        <source>A parametric curvature comb (teeth, envelope, markers at the curvature extrema and inflections) on the selected edges, or on all edges of the selected objects</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Aesthetic_FairCurve</name>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_commands.py" line="39"/>
        <source>Fair curve</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fairing_commands.py" line="40"/>
        <source>Fair the selected edge within a tolerance: fewer curvature extrema (only the significant ones, or as many as asked), straighter LCG pieces, the ends kept G0, G1 or G2; Replace puts it in place of the source</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Aesthetic_FitLAC</name>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_commands.py" line="48"/>
        <source>Fit LAC</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/fit_commands.py" line="49"/>
        <source>The nearest log-aesthetic curve to the selected edge (or to measured points: a Points object, a wire&apos;s vertices): its slope alpha, how far the source is from it (a deviation comb), and Replace to put it in place of the source</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Aesthetic_LACSegment</name>
    <message>
        <location filename="../freecad_aesthetic/gui/lac_commands.py" line="20"/>
        <source>LAC segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/lac_commands.py" line="21"/>
        <source>A G1 log-aesthetic curve (a straight logarithmic curvature graph of slope alpha: clothoid, Nielsen&apos;s spiral, logarithmic spiral, ...) between two selected edge ends: pick two vertices, or two edges (their nearest ends)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Aesthetic_TCubicMaps</name>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_commands.py" line="139"/>
        <source>T-cubic maps</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_commands.py" line="140"/>
        <source>Paper 000&apos;s maps of the affine T-cubic: the LCG slope alpha and the curvature trend over (a, t) and (c, t); a selected T-cubic segment is marked</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Aesthetic_TCubicSegment</name>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_commands.py" line="81"/>
        <source>T-cubic segment</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../freecad_aesthetic/gui/tcubic_commands.py" line="82"/>
        <source>A G1 blend with monotone curvature (an affine Tschirnhausen cubic, an exact cubic B-spline) between two selected edge ends: pick two vertices, or two edges (their nearest ends)</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Workbench</name>
    <message>
        <location filename="../InitGui.py" line="32"/>
        <source>Aesthetic analysis</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <location filename="../InitGui.py" line="33"/>
        <source>&amp;Aesthetic</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
