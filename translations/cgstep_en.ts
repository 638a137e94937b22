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
</context>
<context>
    <name>cgstep::PlaneView</name>
    <message>
        <source>a point you can drag</source>
        <translation type="unfinished"></translation>
    </message>
</context>
<context>
    <name>cgstep::SpaceView</name>
    <message>
        <source>camera: θ %1°  φ %2°</source>
        <extracomment>The world view&apos;s own camera, which the user orbits: not the lesson&apos;s eye.</extracomment>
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
