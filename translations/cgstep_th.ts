<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="th_TH">
<context>
    <name>Export</name>
    <message>
        <source>cannot create the folder %1</source>
        <translation>สร้างโฟลเดอร์ %1 ไม่ได้</translation>
    </message>
    <message>
        <source>cannot write %1</source>
        <translation>เขียนไฟล์ %1 ไม่ได้</translation>
    </message>
</context>
<context>
    <name>LessonLoader</name>
    <message>
        <source>cannot be read: %1</source>
        <translation>อ่านไฟล์ไม่ได้: %1</translation>
    </message>
    <message>
        <source>JSON syntax: %1</source>
        <translation>ไวยากรณ์ JSON ผิด: %1</translation>
    </message>
    <message>
        <source>must hold one JSON object</source>
        <translation>ต้องมีออบเจกต์ JSON หนึ่งออบเจกต์</translation>
    </message>
    <message>
        <source>field &quot;id&quot;: a lesson id such as &quot;L01&quot; is needed</source>
        <translation>ช่อง &quot;id&quot;: ต้องระบุรหัสบทเรียน เช่น &quot;L01&quot;</translation>
    </message>
    <message>
        <source>field &quot;id&quot;: the engine has no lesson &quot;%1&quot; (it has: %2)</source>
        <translation>ช่อง &quot;id&quot;: เอนจินไม่มีบทเรียน &quot;%1&quot; (บทเรียนที่มีคือ %2)</translation>
    </message>
    <message>
        <source>field &quot;steps&quot; must be an object of step kinds</source>
        <translation>ช่อง &quot;steps&quot; ต้องเป็นออบเจกต์ที่มีชนิดของขั้นตอนเป็นคีย์</translation>
    </message>
    <message>
        <source>steps: &quot;%1&quot; is not a step of %2</source>
        <translation>steps: &quot;%1&quot; ไม่ใช่ขั้นตอนของ %2</translation>
    </message>
    <message>
        <source>steps.%1.params must be a list of parameter names</source>
        <translation>steps.%1.params ต้องเป็นรายการชื่อพารามิเตอร์</translation>
    </message>
    <message>
        <source>steps.%1.params: %2 has no parameter &quot;%3&quot;</source>
        <translation>steps.%1.params: %2 ไม่มีพารามิเตอร์ &quot;%3&quot;</translation>
    </message>
    <message>
        <source>field &quot;labels&quot; must be an object</source>
        <translation>ช่อง &quot;labels&quot; ต้องเป็นออบเจกต์</translation>
    </message>
    <message>
        <source>labels.%1: no &quot;%2&quot; text (every label needs every language)</source>
        <translation>labels.%1: ไม่มีข้อความภาษา &quot;%2&quot; (ป้ายทุกป้ายต้องมีครบทุกภาษา)</translation>
    </message>
    <message>
        <source>{#%1} is not a step of %2</source>
        <translation>{#%1} ไม่ใช่ขั้นตอนของ %2</translation>
    </message>
    <message>
        <source>{#%1} appears twice (first at line %2)</source>
        <translation>{#%1} ปรากฏซ้ำ (ครั้งแรกที่บรรทัด %2)</translation>
    </message>
    <message>
        <source>{#%1} has a heading but no text</source>
        <translation>{#%1} มีหัวข้อแต่ไม่มีเนื้อหา</translation>
    </message>
    <message>
        <source> (%1.md has it at line %2)</source>
        <translation> (ใน %1.md อยู่ที่บรรทัด %2)</translation>
    </message>
    <message>
        <source>no text for step {#%1}%2</source>
        <translation>ไม่มีเนื้อหาของขั้นตอน {#%1}%2</translation>
    </message>
    <message>
        <source>no such folder</source>
        <translation>ไม่มีโฟลเดอร์นี้</translation>
    </message>
    <message>
        <source>lesson %1 is already loaded from another folder</source>
        <translation>บทเรียน %1 ถูกโหลดจากโฟลเดอร์อื่นไปแล้ว</translation>
    </message>
    <message>
        <source>holds no lesson folder (a folder with a lesson.json)</source>
        <translation>ไม่มีโฟลเดอร์บทเรียนอยู่เลย (โฟลเดอร์บทเรียนคือโฟลเดอร์ที่มีไฟล์ lesson.json)</translation>
    </message>
    <message>
        <source>a step heading must end with its kind, as in &quot;## Title {#kind}&quot;</source>
        <translation>หัวข้อของขั้นตอนต้องลงท้ายด้วยชนิดของขั้นตอน เช่น &quot;## ชื่อขั้นตอน {#kind}&quot;</translation>
    </message>
    <message>
        <source>the first line must be the lesson&apos;s title, &quot;# Title&quot;</source>
        <translation>บรรทัดแรกต้องเป็นชื่อบทเรียนในรูป &quot;# ชื่อบทเรียน&quot;</translation>
    </message>
    <message>
        <source>is not a folder</source>
        <translation>ไม่ใช่โฟลเดอร์</translation>
    </message>
    <message>
        <source>cannot be read (permission denied)</source>
        <translation>อ่านไม่ได้ (ไม่มีสิทธิ์อ่าน)</translation>
    </message>
    <message>
        <source>is missing (every lesson folder needs one)</source>
        <translation>ไม่มีไฟล์นี้ (ทุกโฟลเดอร์บทเรียนต้องมี)</translation>
    </message>
</context>
<context>
    <name>SceneFile</name>
    <message>
        <source>JSON syntax: %1</source>
        <translation>ไวยากรณ์ JSON ผิด: %1</translation>
    </message>
    <message>
        <source>a scene is one JSON object</source>
        <translation>ฉากต้องเป็นออบเจกต์ JSON หนึ่งออบเจกต์</translation>
    </message>
    <message>
        <source>needs %1 numbers %2, not %3</source>
        <translation>ต้องมีตัวเลข %1 ตัว %2 แต่มี %3 ตัว</translation>
    </message>
    <message>
        <source>needs %1 numbers %2; %3</source>
        <translation>ต้องมีตัวเลข %1 ตัว %2 แต่%3</translation>
    </message>
    <message>
        <source>it is missing</source>
        <translation>ไม่มีค่านี้</translation>
    </message>
    <message>
        <source>found no list</source>
        <translation>ไม่ได้เป็นรายการ</translation>
    </message>
    <message>
        <source>is not a number</source>
        <translation>ไม่ใช่ตัวเลข</translation>
    </message>
    <message>
        <source>is not a finite number</source>
        <translation>ไม่ใช่ตัวเลขที่มีค่าจำกัด</translation>
    </message>
    <message>
        <source>xmin (%1) must be less than xmax (%2)</source>
        <translation>xmin (%1) ต้องน้อยกว่า xmax (%2)</translation>
    </message>
    <message>
        <source>ymin (%1) must be less than ymax (%2)</source>
        <translation>ymin (%1) ต้องน้อยกว่า ymax (%2)</translation>
    </message>
    <message>
        <source>is missing</source>
        <translation>ไม่มีอยู่ในไฟล์</translation>
    </message>
    <message>
        <source>must be a list</source>
        <translation>ต้องเป็นรายการ</translation>
    </message>
    <message>
        <source>this lesson takes no scene</source>
        <translation>บทเรียนนี้ไม่ใช้ไฟล์ฉาก</translation>
    </message>
    <message>
        <source>cannot be read: %1</source>
        <translation>อ่านไฟล์ไม่ได้: %1</translation>
    </message>
    <message>
        <source>is %1 × %2, too small: a width and a height of at least 1e-9, or 1e-9 of its coordinates when they are larger than 1</source>
        <translation>มีขนาด %1 × %2 เล็กเกินไป ความกว้างและความสูงต้องไม่น้อยกว่า 1e-9 หรือไม่น้อยกว่า 1e-9 เท่าของพิกัดเมื่อพิกัดมีค่าเกิน 1</translation>
    </message>
    <message>
        <source>has %1 entries; a scene may have at most %2</source>
        <translation>มี %1 รายการ แต่ฉากหนึ่งมีได้ไม่เกิน %2 รายการ</translation>
    </message>
    <message>
        <source>is larger than 4 MB, the most a scene file may be</source>
        <translation>มีขนาดเกิน 4 MB ซึ่งเป็นขนาดที่ใหญ่ที่สุดที่ไฟล์ฉากมีได้</translation>
    </message>
    <message>
        <source>has fewer than 3 vertices</source>
        <translation>มีจุดยอดน้อยกว่า 3 จุด</translation>
    </message>
    <message>
        <source>has more than %1 vertices</source>
        <translation>มีจุดยอดมากกว่า %1 จุด</translation>
    </message>
    <message>
        <source>repeats a vertex: an edge of zero length</source>
        <translation>มีจุดยอดซ้ำกัน ทำให้มีขอบที่ยาวเป็นศูนย์</translation>
    </message>
    <message>
        <source>has all its vertices on one line: no plane</source>
        <translation>จุดยอดทุกจุดอยู่บนเส้นตรงเดียวกัน จึงไม่มีระนาบ</translation>
    </message>
    <message>
        <source>is not flat: a vertex lies off the plane of the others</source>
        <translation>ไม่แบนราบ มีจุดยอดที่อยู่นอกระนาบของจุดอื่น</translation>
    </message>
    <message>
        <source>is not convex</source>
        <translation>ไม่เป็นรูปหลายเหลี่ยมนูน</translation>
    </message>
    <message>
        <source>must be an object with &quot;vertices&quot;</source>
        <translation>ต้องเป็นออบเจกต์ที่มี &quot;vertices&quot;</translation>
    </message>
    <message>
        <source>is not a colour #rrggbb</source>
        <translation>ไม่ใช่สีในรูปแบบ #rrggbb</translation>
    </message>
    <message>
        <source>must be an object such as {&quot;theta&quot;: 35}</source>
        <translation>ต้องเป็นออบเจกต์ เช่น {&quot;theta&quot;: 35}</translation>
    </message>
    <message>
        <source>is not one of %1</source>
        <translation>ไม่ใช่ค่าใดค่าหนึ่งใน %1</translation>
    </message>
    <message>
        <source>is %1, beyond ±1e12, the largest coordinate a scene may have</source>
        <translation>มีค่า %1 เกิน ±1e12 ซึ่งเป็นพิกัดที่ใหญ่ที่สุดที่ฉากมีได้</translation>
    </message>
</context>
<context>
    <name>cgstep::MainWindow</name>
    <message>
        <source>About cgstep</source>
        <translation>เกี่ยวกับ cgstep</translation>
    </message>
    <message>
        <source>&lt;h3&gt;cgstep %1&lt;/h3&gt;&lt;p&gt;The computer-graphics pipeline, step by step: how a point becomes a pixel.&lt;/p&gt;&lt;p&gt;Built on the 1988 thesis &lt;i&gt;คอมพิวเตอร์กราฟิก (Computer Graphics)&lt;/i&gt; by Thanawin Thanyanurak and Winij Panamaeta, advised by Dr. Boonwat Attachoo, King Mongkut&apos;s Institute of Technology Ladkrabang. The thesis is cited by section and figure; the lesson text is written anew.&lt;/p&gt;</source>
        <translation>&lt;h3&gt;cgstep %1&lt;/h3&gt;&lt;p&gt;ขั้นตอนของคอมพิวเตอร์กราฟิกทีละขั้น ตั้งแต่จุดหนึ่งจุดจนกลายเป็นพิกเซลบนจอภาพ&lt;/p&gt;&lt;p&gt;สร้างจากปริญญานิพนธ์ &lt;i&gt;คอมพิวเตอร์กราฟิก (Computer Graphics)&lt;/i&gt; ปีการศึกษา 2531 (ค.ศ. 1988) โดย Thanawin Thanyanurak และ Winij Panamaeta อาจารย์ที่ปรึกษา Dr. Boonwat Attachoo ภาควิชาวิศวกรรมคอมพิวเตอร์ คณะวิศวกรรมศาสตร์ สถาบันเทคโนโลยีพระจอมเกล้าเจ้าคุณทหารลาดกระบัง โปรแกรมอ้างอิงปริญญานิพนธ์ตามหัวข้อและหมายเลขรูป ส่วนเนื้อหาบทเรียนเรียบเรียงขึ้นใหม่&lt;/p&gt;</translation>
    </message>
    <message>
        <source>Close</source>
        <translation>ปิด</translation>
    </message>
    <message>
        <source>&amp;File</source>
        <translation>ไฟล์ (&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Export lesson screenshots…</source>
        <translation>ส่งออกภาพหน้าจอของบทเรียน… (&amp;E)</translation>
    </message>
    <message>
        <source>&amp;Quit</source>
        <translation>ออกจากโปรแกรม (&amp;Q)</translation>
    </message>
    <message>
        <source>&amp;View</source>
        <translation>มุมมอง (&amp;V)</translation>
    </message>
    <message>
        <source>&amp;Fit drawing</source>
        <translation>จัดภาพให้พอดีกรอบ (&amp;F)</translation>
    </message>
    <message>
        <source>Zoom &amp;in</source>
        <translation>ซูมเข้า (&amp;I)</translation>
    </message>
    <message>
        <source>Zoom &amp;out</source>
        <translation>ซูมออก (&amp;O)</translation>
    </message>
    <message>
        <source>&amp;Larger text</source>
        <translation>ตัวอักษรใหญ่ขึ้น (&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Smaller text</source>
        <translation>ตัวอักษรเล็กลง (&amp;S)</translation>
    </message>
    <message>
        <source>F&amp;ull screen</source>
        <translation>เต็มจอ (&amp;U)</translation>
    </message>
    <message>
        <source>&amp;Step</source>
        <translation>ขั้นตอน (&amp;S)</translation>
    </message>
    <message>
        <source>&amp;First step</source>
        <translation>ขั้นแรก (&amp;F)</translation>
    </message>
    <message>
        <source>&amp;Previous step</source>
        <translation>ขั้นก่อนหน้า (&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Next step</source>
        <translation>ขั้นถัดไป (&amp;N)</translation>
    </message>
    <message>
        <source>&amp;Last step</source>
        <translation>ขั้นสุดท้าย (&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Language</source>
        <translation>ภาษา (&amp;L)</translation>
    </message>
    <message>
        <source>&amp;Switch language</source>
        <extracomment>Menu item that toggles between Thai and English (Ctrl+L).</extracomment>
        <translation>สลับภาษา (&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Help</source>
        <translation>ช่วยเหลือ (&amp;H)</translation>
    </message>
    <message>
        <source>&amp;About cgstep</source>
        <translation>เกี่ยวกับ cgstep (&amp;A)</translation>
    </message>
    <message>
        <source>Lessons</source>
        <translation>บทเรียน</translation>
    </message>
    <message>
        <source>Matrices and values</source>
        <translation>เมตริกซ์และค่าที่คำนวณได้</translation>
    </message>
    <message>
        <source>Parameters</source>
        <translation>พารามิเตอร์</translation>
    </message>
    <message>
        <source>cgstep — %1 · %2</source>
        <extracomment>Window title: the lesson id and its title.</extracomment>
        <translation>cgstep — %1 · %2</translation>
    </message>
    <message>
        <source>Export the screenshots of %1 to</source>
        <translation>ส่งออกภาพหน้าจอของ %1 ไปไว้ที่</translation>
    </message>
    <message>
        <source>Export</source>
        <translation>ส่งออก</translation>
    </message>
    <message>
        <source>OK</source>
        <translation>ตกลง</translation>
    </message>
    <message>
        <source>&amp;Open scene…</source>
        <translation>เปิดฉาก… (&amp;O)</translation>
    </message>
    <message>
        <source>&amp;Save scene…</source>
        <translation>บันทึกฉาก… (&amp;S)</translation>
    </message>
    <message>
        <source>&amp;Reset scene</source>
        <translation>คืนฉากเริ่มต้น (&amp;R)</translation>
    </message>
    <message>
        <source>Problems in the lesson files (%1); the lessons concerned are left out:</source>
        <translation>พบปัญหาในไฟล์บทเรียน %1 จุด บทเรียนที่เกี่ยวข้องจึงไม่ได้เปิดให้ใช้:</translation>
    </message>
    <message>
        <source>Screenshots written: %1, in %2.</source>
        <translation>บันทึกภาพหน้าจอ %1 ภาพไว้ที่ %2 แล้ว</translation>
    </message>
    <message>
        <source>Open a scene for %1</source>
        <translation>เปิดฉากสำหรับ %1</translation>
    </message>
    <message>
        <source>Scenes (*.json);;All files (*)</source>
        <translation>ไฟล์ฉาก (*.json);;ทุกไฟล์ (*)</translation>
    </message>
    <message>
        <source>Open scene</source>
        <translation>เปิดฉาก</translation>
    </message>
    <message>
        <source>The scene was not opened:
%1</source>
        <translation>ไม่ได้เปิดฉากนี้:
%1</translation>
    </message>
    <message>
        <source>Save the scene of %1</source>
        <translation>บันทึกฉากของ %1</translation>
    </message>
    <message>
        <source>Scenes (*.json)</source>
        <translation>ไฟล์ฉาก (*.json)</translation>
    </message>
    <message>
        <source>Save scene</source>
        <translation>บันทึกฉาก</translation>
    </message>
    <message>
        <source>The scene was not saved: %1</source>
        <translation>บันทึกฉากไม่สำเร็จ: %1</translation>
    </message>
    <message>
        <source>This lesson takes no scene.</source>
        <translation>บทเรียนนี้ไม่ใช้ไฟล์ฉาก</translation>
    </message>
    <message>
        <source>&amp;Presentation layout</source>
        <extracomment>View menu: the layout for a projector (F5): the drawing large, text and values beside it.</extracomment>
        <translation>มุมมองสำหรับการบรรยาย (&amp;P)</translation>
    </message>
    <message>
        <source>%1: view.%2 = %3 is out of the lesson&apos;s range</source>
        <translation>%1: ค่า view.%2 = %3 อยู่นอกช่วงที่บทเรียนนี้รับได้</translation>
    </message>
</context>
<context>
    <name>cgstep::MatrixPanel</name>
    <message>
        <source>This step has no matrix: it is about the drawing.</source>
        <translation>ขั้นตอนนี้ไม่มีเมตริกซ์ ให้ดูที่ภาพวาด</translation>
    </message>
</context>
<context>
    <name>cgstep::ParamPanel</name>
    <message>
        <source>Nothing to change on this step.</source>
        <translation>ขั้นตอนนี้ไม่มีค่าให้ปรับ</translation>
    </message>
    <message>
        <source>— choose a figure —</source>
        <translation>— เลือกรูป —</translation>
    </message>
    <message>
        <source>Figure:</source>
        <translation>รูป:</translation>
    </message>
</context>
<context>
    <name>cgstep::PlaneView</name>
    <message>
        <source>a point you can drag</source>
        <translation>จุดที่ลากย้ายได้</translation>
    </message>
</context>
<context>
    <name>cgstep::SpaceView</name>
    <message>
        <source>camera: θ %1°  φ %2°</source>
        <extracomment>The world view&apos;s own camera, which the user orbits: not the lesson&apos;s eye.</extracomment>
        <translation>กล้อง: θ %1°  φ %2°</translation>
    </message>
</context>
<context>
    <name>cgstep::StepBar</name>
    <message>
        <source>First step (Home)</source>
        <translation>ขั้นแรก (Home)</translation>
    </message>
    <message>
        <source>Previous step (Left, Page Up)</source>
        <translation>ขั้นก่อนหน้า (ลูกศรซ้าย, Page Up)</translation>
    </message>
    <message>
        <source>Next step (Right, Page Down, Space)</source>
        <translation>ขั้นถัดไป (ลูกศรขวา, Page Down, Space)</translation>
    </message>
    <message>
        <source>Last step (End)</source>
        <translation>ขั้นสุดท้าย (End)</translation>
    </message>
    <message>
        <source>Step %1 of %2</source>
        <extracomment>The position in the lesson&apos;s walk-through, e.g. &quot;Step 3 of 16&quot;.</extracomment>
        <translation>ขั้นที่ %1 จาก %2</translation>
    </message>
    <message>
        <source>No lesson open</source>
        <translation>ยังไม่ได้เปิดบทเรียน</translation>
    </message>
</context>
</TS>
