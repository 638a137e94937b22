<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="en_US">
<context>
    <name>Export</name>
    <message>
        <source>cannot create the folder %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot write %1: %2</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Handout</name>
    <message>
        <source>page %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The thesis: %1</source>
        <extracomment>The handout&apos;s title page: the thesis&apos;s sections this lesson covers.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Computer graphics (คอมพิวเตอร์กราฟิก), KMITL, 1988</source>
        <extracomment>The thesis the lessons follow: its Thai title and where it was written.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Steps</source>
        <extracomment>The handout&apos;s title page: the heading over the list of the lesson&apos;s steps.</extracomment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>Lab</name>
    <message>
        <source>the sphere&apos;s levels (L12)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>shading a faceted sphere (L11)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>hidden lines and surfaces (L09, L10)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>edge intersection (L09)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>containment (L09)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>normalised depth (L07)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the 600 facets rasterised</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>as printed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>corrected</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>direct</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flat, normal at endpoint 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>flat, normal at the centre</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Gouraud</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>per pixel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exact sphere</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pair tests</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>masking</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>z-buffer</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ray cast</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>determinant</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>slope</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>angle sum</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>half planes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>depth one level covers</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>pairs ordered</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>grey levels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fraction of pixels</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fraction of edge length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fraction failed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fraction misclassified</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fraction ordered wrongly</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>depth units</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>polygons</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>image size</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>facets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>distance from the failing case</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>K1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>K2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>precision</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Pareto front: nothing both faster and more accurate</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>median time (ms)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>error (%1; 0 drawn at the floor)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>fraction wrong (0 drawn at the floor)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>mean grey-level error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> the mesh chosen: %1 facets</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, near a vertex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>, near an edge</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 (0 drawn at the left end)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1-bit</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>LessonLoader</name>
    <message>
        <source>cannot be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>JSON syntax: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must hold one JSON object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>field &quot;id&quot;: a lesson id such as &quot;L01&quot; is needed</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>field &quot;id&quot;: the engine has no lesson &quot;%1&quot; (it has: %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>field &quot;steps&quot; must be an object of step kinds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>steps: &quot;%1&quot; is not a step of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>steps.%1.params must be a list of parameter names</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>steps.%1.params: %2 has no parameter &quot;%3&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>field &quot;labels&quot; must be an object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>labels.%1: no &quot;%2&quot; text (every label needs every language)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{#%1} is not a step of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{#%1} appears twice (first at line %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>{#%1} has a heading but no text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source> (%1.md has it at line %2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no text for step {#%1}%2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>no such folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>lesson %1 is already loaded from another folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>holds no lesson folder (a folder with a lesson.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a step heading must end with its kind, as in &quot;## Title {#kind}&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>the first line must be the lesson&apos;s title, &quot;# Title&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is not a folder</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot be read (permission denied)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is missing (every lesson folder needs one)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exercises.%1.%2: no &quot;%3&quot; text (every exercise needs every language)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exercises.%1.from.entry must be [row, column], each from 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exercises.%1.from must name a &quot;scalar&quot;, a &quot;matrix&quot; with its &quot;entry&quot;, &quot;points&quot; with an &quot;index&quot;, or a &quot;decision&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exercises.%1.from: the record&apos;s name is empty</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exercises.%1: this answer cannot come from that record (a point from points or a decision&apos;s two inputs, bits and choices from a decision)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>field &quot;exercises&quot; must be an object of step kinds</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exercises: &quot;%1&quot; is not a step of %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exercises.%1.answer must be number, point, bits or choice</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exercises.%1.tolerance must be a number ≥ 0</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>exercises.%1.choices must list at least two outcomes</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>field &quot;practice&quot; must be an object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>practice.params.%1 must be [from, to] within the parameter&apos;s range</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>SceneFile</name>
    <message>
        <source>JSON syntax: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a scene is one JSON object</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>needs %1 numbers %2, not %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>needs %1 numbers %2; %3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>it is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>found no list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is not a number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is not a finite number</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>xmin (%1) must be less than xmax (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>ymin (%1) must be less than ymax (%2)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is missing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be a list</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>this lesson takes no scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cannot be read: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is %1 × %2, too small: a width and a height of at least 1e-9, or 1e-9 of its coordinates when they are larger than 1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>has %1 entries; a scene may have at most %2</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is larger than 4 MB, the most a scene file may be</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>has fewer than 3 vertices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>has more than %1 vertices</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>repeats a vertex: an edge of zero length</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>has all its vertices on one line: no plane</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is not flat: a vertex lies off the plane of the others</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is not convex</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be an object with &quot;vertices&quot;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is not a colour #rrggbb</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>must be an object such as {&quot;theta&quot;: 35}</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is not one of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>is %1, beyond ±1e12, the largest coordinate a scene may have</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>cgstep::ExerciseBox</name>
    <message>
        <source>That cannot be read as an answer: %1</source>
        <extracomment>Practice: the typed answer could not be read as the kind of answer asked for.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Practice: predict, then reveal</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Check</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Another one</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Set</source>
        <extracomment>Practice: the numbered set the draws come from; the same set gives everyone the same draws.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1 of %2 right first time</source>
        <extracomment>Practice: how many exercises of the lesson were answered, and how many right the first time.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This step asks nothing: go on to the next one, or draw another one.</source>
        <extracomment>Practice: on a step that asks nothing.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a number, as 0.5 or −3</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>a point: x, y</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>four bits T B R L, as 0110</source>
        <extracomment>Practice: an outcode is typed as its four bits, top, bottom, right, left.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The question is in the text. Your answer:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Not yet: read the hint in the text and try once more.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right, the first time: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Right, at the second try: %1.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The answer is %1; the step now shows how it comes.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>cgstep::LabWindow</name>
    <message>
        <source>Export the chart</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measuring…</source>
        <translation type="unfinished"></translation>
    </message>
    <message numerus="yes">
        <source>Cancelled: %n rows measured</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n rows measured</source>
        <translation type="unfinished">
            <numerusform></numerusform>
            <numerusform></numerusform>
        </translation>
    </message>
    <message>
        <source>Lab: speed against accuracy</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Quick</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Measure</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Time against error</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cost as the scene grows</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Where a method fails</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Tessellation</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each method is a point: its median time and its error against an exact reference written apart from it. On the dashed front no method is both faster and more accurate.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The hidden-surface methods on seeded scenes of more and more polygons: the pair tests grow with the pairs, the z-buffer with the pixels.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Cases at a shrinking distance from where a method fails (an edge turning vertical, a point nearing an edge or a vertex): the fraction it gets wrong.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each shading on finer and finer spheres at 256 × 256 against the exact sphere; the dashed line is the coarsest mesh Gouraud needs for the default bounds.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Nothing measured yet</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Each method is a point: its median time and its error against an exact reference written apart from it. Here the fastest method is also the most accurate.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>cgstep::MainWindow</name>
    <message>
        <source>About cgstep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&lt;h3&gt;cgstep %1&lt;/h3&gt;&lt;p&gt;The computer-graphics pipeline, step by step: how a point becomes a pixel.&lt;/p&gt;&lt;p&gt;Built on the 1988 thesis &lt;i&gt;คอมพิวเตอร์กราฟิก (Computer Graphics)&lt;/i&gt; by Thanawin Thanyanurak and Winij Panamaeta, advised by Dr. Boonwat Attachoo, King Mongkut&apos;s Institute of Technology Ladkrabang. The thesis is cited by section and figure; the lesson text is written anew.&lt;/p&gt;</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Close</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Export lesson screenshots…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Fit drawing</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Larger text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Smaller text</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>F&amp;ull screen</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;First step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Previous step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Next step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Last step</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Switch language</source>
        <extracomment>Menu item that toggles between Thai and English (Ctrl+L).</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;About cgstep</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Lessons</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Matrices and values</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>cgstep — %1 · %2</source>
        <extracomment>Window title: the lesson id and its title.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export the screenshots of %1 to</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>OK</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Open scene…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Save scene…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Reset scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Problems in the lesson files (%1); the lessons concerned are left out:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Screenshots written: %1, in %2.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open a scene for %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenes (*.json);;All files (*)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Open scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The scene was not opened:
%1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save the scene of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Scenes (*.json)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Save scene</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>The scene was not saved: %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>This lesson takes no scene.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Presentation layout</source>
        <extracomment>View menu: the layout for a projector (F5): the drawing large, text and values beside it.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>%1: view.%2 = %3 is out of the lesson&apos;s range</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Lab: speed against accuracy…</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export &amp;handout (PDF)…</source>
        <extracomment>File menu: the lesson as a PDF to print, a page per step.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Practice: predict, then reveal</source>
        <extracomment>Step menu: exercises on (each exercise step asks for its result before it shows it).</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>&amp;Another one</source>
        <extracomment>Step menu: fresh numbers for the exercises, from the practice set.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Export the handout of %1</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Handout written: %1 pages, in %2.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>cgstep::MatrixPanel</name>
    <message>
        <source>This step has no matrix: it is about the drawing.</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>cgstep::ParamPanel</name>
    <message>
        <source>Nothing to change on this step.</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>— choose a figure —</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Figure:</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Play: sweep this value (a click or a key stops it)</source>
        <extracomment>The play button beside a parameter&apos;s slider.</extracomment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>cgstep::PlaneView</name>
    <message>
        <source>a point you can drag</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>cgstep::Practice</name>
    <message>
        <source>Hint:</source>
        <extracomment>Practice: shown under the question after a wrong first answer.</extracomment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>cgstep::SpaceView</name>
    <message>
        <source>view turned %1°, tilted %2°</source>
        <extracomment>The world view&apos;s own camera, which the user orbits with the mouse: turned about the vertical, tilted from straight down. Not the lesson&apos;s eye; no θ or φ here.</extracomment>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>cgstep::StepBar</name>
    <message>
        <source>First step (Home)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Previous step (Left, Page Up)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Next step (Right, Page Down, Space)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Last step (End)</source>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <extracomment>The position in the lesson&apos;s walk-through, e.g. &quot;Step 3 of 16&quot;.</extracomment>
        <translation type="unfinished"></translation>
    </message>
    <message>
        <source>No lesson open</source>
        <translation type="unfinished"></translation>
    </message>
</context>
</TS>
