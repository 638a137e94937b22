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
    <message>
        <source>cannot write %1: %2</source>
        <translation>เขียนไฟล์ %1 ไม่ได้: %2</translation>
    </message>
</context>
<context>
    <name>Handout</name>
    <message>
        <source>page %1</source>
        <translation>หน้า %1</translation>
    </message>
    <message>
        <source>The thesis: %1</source>
        <extracomment>The handout&apos;s title page: the thesis&apos;s sections this lesson covers.</extracomment>
        <translation>หัวข้อในวิทยานิพนธ์: %1</translation>
    </message>
    <message>
        <source>Computer graphics (คอมพิวเตอร์กราฟิก), KMITL, 1988</source>
        <extracomment>The thesis the lessons follow: its Thai title and where it was written.</extracomment>
        <translation>วิทยานิพนธ์เรื่อง “คอมพิวเตอร์กราฟิก” สถาบันเทคโนโลยีพระจอมเกล้าเจ้าคุณทหารลาดกระบัง พ.ศ. 2531</translation>
    </message>
    <message>
        <source>Steps</source>
        <extracomment>The handout&apos;s title page: the heading over the list of the lesson&apos;s steps.</extracomment>
        <translation>ขั้นตอน</translation>
    </message>
</context>
<context>
    <name>Lab</name>
    <message>
        <source>the sphere&apos;s levels (L12)</source>
        <translation>ระดับความเข้มของทรงกลม (L12)</translation>
    </message>
    <message>
        <source>shading a faceted sphere (L11)</source>
        <translation>การให้แสงเงาทรงกลมที่ประกอบจากระนาบย่อย (L11)</translation>
    </message>
    <message>
        <source>hidden lines and surfaces (L09, L10)</source>
        <translation>การกำจัดเส้นและพื้นผิวที่ถูกบัง (L09, L10)</translation>
    </message>
    <message>
        <source>edge intersection (L09)</source>
        <translation>การหาจุดตัดของขอบ (L09)</translation>
    </message>
    <message>
        <source>containment (L09)</source>
        <translation>การตรวจว่าจุดอยู่ภายในรูป (L09)</translation>
    </message>
    <message>
        <source>normalised depth (L07)</source>
        <translation>ความลึกที่ปรับค่าแล้ว (L07)</translation>
    </message>
    <message>
        <source>the 600 facets rasterised</source>
        <translation>การแปลงพื้นผิว 600 พื้นผิวเป็นจุดภาพ</translation>
    </message>
    <message>
        <source>as printed</source>
        <translation>ตามที่พิมพ์</translation>
    </message>
    <message>
        <source>corrected</source>
        <translation>ที่แก้แล้ว</translation>
    </message>
    <message>
        <source>direct</source>
        <translation>คำนวณตรง</translation>
    </message>
    <message>
        <source>flat, normal at endpoint 1</source>
        <translation>แบบแบนราบ ใช้เวกเตอร์ตั้งฉากที่จุดปลายที่ 1</translation>
    </message>
    <message>
        <source>flat, normal at the centre</source>
        <translation>แบบแบนราบ ใช้เวกเตอร์ตั้งฉากที่จุดกึ่งกลาง</translation>
    </message>
    <message>
        <source>Gouraud</source>
        <translation>แบบ Gouraud</translation>
    </message>
    <message>
        <source>per pixel</source>
        <translation>ทีละจุดภาพ</translation>
    </message>
    <message>
        <source>exact sphere</source>
        <translation>ทรงกลมที่แท้จริง</translation>
    </message>
    <message>
        <source>pair tests</source>
        <translation>การทดสอบทีละคู่</translation>
    </message>
    <message>
        <source>masking</source>
        <translation>เทคนิคการมาสก์กิ้ง</translation>
    </message>
    <message>
        <source>z-buffer</source>
        <translation>บัฟเฟอร์ความลึก (z-buffer)</translation>
    </message>
    <message>
        <source>ray cast</source>
        <translation>การยิงรังสี</translation>
    </message>
    <message>
        <source>determinant</source>
        <translation>ดีเทอร์มิแนนต์</translation>
    </message>
    <message>
        <source>slope</source>
        <translation>ความชัน</translation>
    </message>
    <message>
        <source>angle sum</source>
        <translation>ผลรวมของมุม</translation>
    </message>
    <message>
        <source>half planes</source>
        <translation>ครึ่งระนาบ</translation>
    </message>
    <message>
        <source>depth one level covers</source>
        <translation>ช่วงความลึกของหนึ่งระดับ</translation>
    </message>
    <message>
        <source>pairs ordered</source>
        <translation>การเรียงลำดับคู่</translation>
    </message>
    <message>
        <source>grey levels</source>
        <translation>ระดับสีเทา</translation>
    </message>
    <message>
        <source>fraction of pixels</source>
        <translation>สัดส่วนของจุดภาพ</translation>
    </message>
    <message>
        <source>fraction of edge length</source>
        <translation>สัดส่วนของความยาวขอบ</translation>
    </message>
    <message>
        <source>fraction failed</source>
        <translation>สัดส่วนที่ล้มเหลว</translation>
    </message>
    <message>
        <source>fraction misclassified</source>
        <translation>สัดส่วนที่จำแนกผิด</translation>
    </message>
    <message>
        <source>fraction ordered wrongly</source>
        <translation>สัดส่วนที่เรียงลำดับผิด</translation>
    </message>
    <message>
        <source>depth units</source>
        <translation>หน่วยความลึก</translation>
    </message>
    <message>
        <source>polygons</source>
        <translation>จำนวนรูปหลายเหลี่ยม</translation>
    </message>
    <message>
        <source>image size</source>
        <translation>ขนาดภาพ</translation>
    </message>
    <message>
        <source>facets</source>
        <translation>จำนวนพื้นผิว</translation>
    </message>
    <message>
        <source>distance from the failing case</source>
        <translation>ระยะห่างจากกรณีที่วิธีล้มเหลว</translation>
    </message>
    <message>
        <source>K1</source>
        <translation>K1</translation>
    </message>
    <message>
        <source>K2</source>
        <translation>K2</translation>
    </message>
    <message>
        <source>precision</source>
        <translation>ความละเอียดของตัวเลข</translation>
    </message>
    <message>
        <source>Pareto front: nothing both faster and more accurate</source>
        <translation>แนวพาเรโต: ไม่มีวิธีใดที่ทั้งเร็วกว่าและแม่นยำกว่า</translation>
    </message>
    <message>
        <source>median time (ms)</source>
        <translation>เวลามัธยฐาน (มิลลิวินาที)</translation>
    </message>
    <message>
        <source>error (%1; 0 drawn at the floor)</source>
        <translation>ความผิดพลาด (%1 ค่า 0 วาดไว้ที่ขอบล่าง)</translation>
    </message>
    <message>
        <source>fraction wrong (0 drawn at the floor)</source>
        <translation>สัดส่วนที่ผิด (ค่า 0 วาดไว้ที่ขอบล่าง)</translation>
    </message>
    <message>
        <source>mean grey-level error</source>
        <translation>ความผิดพลาดเฉลี่ยของระดับสีเทา</translation>
    </message>
    <message>
        <source> the mesh chosen: %1 facets</source>
        <translation> ทรงกลมที่เลือก: %1 พื้นผิว</translation>
    </message>
    <message>
        <source>, near a vertex</source>
        <translation> ใกล้จุดยอด</translation>
    </message>
    <message>
        <source>, near an edge</source>
        <translation> ใกล้ขอบ</translation>
    </message>
    <message>
        <source>%1 (0 drawn at the left end)</source>
        <translation>%1 (ค่า 0 วาดไว้ที่ปลายซ้าย)</translation>
    </message>
    <message>
        <source>%1-bit</source>
        <translation>%1 บิต</translation>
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
    <message>
        <source>exercises.%1.%2: no &quot;%3&quot; text (every exercise needs every language)</source>
        <translation>exercises.%1.%2: ไม่มีข้อความภาษา &quot;%3&quot; (แบบฝึกหัดทุกข้อต้องมีทุกภาษา)</translation>
    </message>
    <message>
        <source>exercises.%1.from.entry must be [row, column], each from 1</source>
        <translation>exercises.%1.from.entry ต้องเป็น [แถว, หลัก] นับจาก 1</translation>
    </message>
    <message>
        <source>exercises.%1.from must name a &quot;scalar&quot;, a &quot;matrix&quot; with its &quot;entry&quot;, &quot;points&quot; with an &quot;index&quot;, or a &quot;decision&quot;</source>
        <translation>exercises.%1.from ต้องระบุ &quot;scalar&quot; หรือ &quot;matrix&quot; พร้อม &quot;entry&quot; หรือ &quot;points&quot; พร้อม &quot;index&quot; หรือ &quot;decision&quot;</translation>
    </message>
    <message>
        <source>exercises.%1.from: the record&apos;s name is empty</source>
        <translation>exercises.%1.from: ชื่อของค่าที่บันทึกว่างอยู่</translation>
    </message>
    <message>
        <source>exercises.%1: this answer cannot come from that record (a point from points or a decision&apos;s two inputs, bits and choices from a decision)</source>
        <translation>exercises.%1: คำตอบชนิดนี้มาจากค่าที่บันทึกนั้นไม่ได้ (จุดมาจาก points หรือค่าสองค่าของ decision บิตและตัวเลือกมาจาก decision)</translation>
    </message>
    <message>
        <source>field &quot;exercises&quot; must be an object of step kinds</source>
        <translation>ช่อง &quot;exercises&quot; ต้องเป็นอ็อบเจกต์ของชนิดขั้นตอน</translation>
    </message>
    <message>
        <source>exercises: &quot;%1&quot; is not a step of %2</source>
        <translation>exercises: &quot;%1&quot; ไม่ใช่ขั้นตอนของ %2</translation>
    </message>
    <message>
        <source>exercises.%1.answer must be number, point, bits or choice</source>
        <translation>exercises.%1.answer ต้องเป็น number, point, bits หรือ choice</translation>
    </message>
    <message>
        <source>exercises.%1.tolerance must be a number ≥ 0</source>
        <translation>exercises.%1.tolerance ต้องเป็นจำนวนที่ไม่ติดลบ</translation>
    </message>
    <message>
        <source>exercises.%1.choices must list at least two outcomes</source>
        <translation>exercises.%1.choices ต้องมีผลลัพธ์ให้เลือกอย่างน้อยสองแบบ</translation>
    </message>
    <message>
        <source>field &quot;practice&quot; must be an object</source>
        <translation>ช่อง &quot;practice&quot; ต้องเป็นอ็อบเจกต์</translation>
    </message>
    <message>
        <source>practice.params.%1 must be [from, to] within the parameter&apos;s range</source>
        <translation>practice.params.%1 ต้องเป็น [ค่าเริ่ม, ค่าสุดท้าย] ที่อยู่ในช่วงของพารามิเตอร์</translation>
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
    <name>cgstep::ExerciseBox</name>
    <message>
        <source>That cannot be read as an answer: %1</source>
        <extracomment>Practice: the typed answer could not be read as the kind of answer asked for.</extracomment>
        <translation>อ่านเป็นคำตอบไม่ได้ ให้ตอบในรูป %1</translation>
    </message>
    <message>
        <source>Practice: predict, then reveal</source>
        <translation>ฝึกทำ: คาดคำตอบก่อน แล้วจึงดูเฉลย</translation>
    </message>
    <message>
        <source>Check</source>
        <translation>ตรวจคำตอบ</translation>
    </message>
    <message>
        <source>Another one</source>
        <translation>ข้อใหม่</translation>
    </message>
    <message>
        <source>Set</source>
        <extracomment>Practice: the numbered set the draws come from; the same set gives everyone the same draws.</extracomment>
        <translation>ชุดที่</translation>
    </message>
    <message>
        <source>%1 of %2 right first time</source>
        <extracomment>Practice: how many exercises of the lesson were answered, and how many right the first time.</extracomment>
        <translation>ถูกในครั้งแรก %1 จาก %2 ข้อ</translation>
    </message>
    <message>
        <source>This step asks nothing: go on to the next one, or draw another one.</source>
        <extracomment>Practice: on a step that asks nothing.</extracomment>
        <translation>ขั้นนี้ไม่มีคำถาม ไปยังขั้นถัดไป หรือกดข้อใหม่</translation>
    </message>
    <message>
        <source>a number, as 0.5 or −3</source>
        <translation>ตัวเลข เช่น 0.5 หรือ −3</translation>
    </message>
    <message>
        <source>a point: x, y</source>
        <translation>จุด: x, y</translation>
    </message>
    <message>
        <source>four bits T B R L, as 0110</source>
        <extracomment>Practice: an outcode is typed as its four bits, top, bottom, right, left.</extracomment>
        <translation>บิตสี่ตัว T B R L เช่น 0110</translation>
    </message>
    <message>
        <source>The question is in the text. Your answer:</source>
        <translation>คำถามอยู่ในช่องข้อความ คำตอบของคุณ:</translation>
    </message>
    <message>
        <source>Not yet: read the hint in the text and try once more.</source>
        <translation>ยังไม่ถูก อ่านคำใบ้ในช่องข้อความแล้วลองอีกครั้ง</translation>
    </message>
    <message>
        <source>Right, the first time: %1.</source>
        <translation>ถูกต้องตั้งแต่ครั้งแรก: %1</translation>
    </message>
    <message>
        <source>Right, at the second try: %1.</source>
        <translation>ถูกต้องในครั้งที่สอง: %1</translation>
    </message>
    <message>
        <source>The answer is %1; the step now shows how it comes.</source>
        <translation>คำตอบคือ %1 ตอนนี้ขั้นตอนแสดงวิธีหาคำตอบแล้ว</translation>
    </message>
</context>
<context>
    <name>cgstep::LabWindow</name>
    <message>
        <source>Export the chart</source>
        <translation>ส่งออกแผนภูมิ</translation>
    </message>
    <message>
        <source>Cannot write %1</source>
        <translation>เขียนไฟล์ %1 ไม่ได้</translation>
    </message>
    <message>
        <source>Measuring…</source>
        <translation>กำลังวัด…</translation>
    </message>
    <message numerus="yes">
        <source>Cancelled: %n rows measured</source>
        <translation>
            <numerusform>ยกเลิกแล้ว: วัดได้ %n แถว</numerusform>
        </translation>
    </message>
    <message numerus="yes">
        <source>%n rows measured</source>
        <translation>
            <numerusform>วัดได้ %n แถว</numerusform>
        </translation>
    </message>
    <message>
        <source>Lab: speed against accuracy</source>
        <translation>ห้องทดลอง: ความเร็วเทียบกับความแม่นยำ</translation>
    </message>
    <message>
        <source>Quick</source>
        <translation>แบบเร็ว</translation>
    </message>
    <message>
        <source>Measure</source>
        <translation>วัด</translation>
    </message>
    <message>
        <source>Cancel</source>
        <translation>ยกเลิก</translation>
    </message>
    <message>
        <source>Time against error</source>
        <translation>เวลาเทียบกับความผิดพลาด</translation>
    </message>
    <message>
        <source>Cost as the scene grows</source>
        <translation>ต้นทุนเมื่อฉากใหญ่ขึ้น</translation>
    </message>
    <message>
        <source>Where a method fails</source>
        <translation>จุดที่วิธีล้มเหลว</translation>
    </message>
    <message>
        <source>Tessellation</source>
        <translation>ความละเอียดของพื้นผิว</translation>
    </message>
    <message>
        <source>Each method is a point: its median time and its error against an exact reference written apart from it. On the dashed front no method is both faster and more accurate.</source>
        <translation>แต่ละวิธีคือจุดหนึ่งจุด แสดงเวลามัธยฐานและความผิดพลาดเมื่อเทียบกับคำตอบที่แท้จริงซึ่งคำนวณแยกต่างหาก บนแนวเส้นประ ไม่มีวิธีใดที่ทั้งเร็วกว่าและแม่นยำกว่า</translation>
    </message>
    <message>
        <source>The hidden-surface methods on seeded scenes of more and more polygons: the pair tests grow with the pairs, the z-buffer with the pixels.</source>
        <translation>วิธีกำจัดพื้นผิวที่ถูกบังบนฉากสุ่มที่มีรูปหลายเหลี่ยมมากขึ้นเรื่อย ๆ การทดสอบทีละคู่โตตามจำนวนคู่ ส่วนบัฟเฟอร์ความลึกโตตามจำนวนจุดภาพ</translation>
    </message>
    <message>
        <source>Cases at a shrinking distance from where a method fails (an edge turning vertical, a point nearing an edge or a vertex): the fraction it gets wrong.</source>
        <translation>กรณีที่เข้าใกล้จุดที่วิธีล้มเหลวขึ้นเรื่อย ๆ (ขอบที่เกือบเป็นเส้นดิ่ง จุดที่เข้าใกล้ขอบหรือจุดยอด) และสัดส่วนที่วิธีนั้นให้ผลผิด</translation>
    </message>
    <message>
        <source>Each shading on finer and finer spheres at 256 × 256 against the exact sphere; the dashed line is the coarsest mesh Gouraud needs for the default bounds.</source>
        <translation>การให้แสงเงาแต่ละแบบบนทรงกลมที่ละเอียดขึ้นเรื่อย ๆ ขนาด 256 × 256 เทียบกับทรงกลมที่แท้จริง เส้นประคือทรงกลมที่หยาบที่สุดที่แบบ Gouraud ต้องใช้เพื่อให้อยู่ในเกณฑ์ที่กำหนด</translation>
    </message>
    <message>
        <source>Nothing measured yet</source>
        <translation>ยังไม่ได้วัด</translation>
    </message>
    <message>
        <source>Each method is a point: its median time and its error against an exact reference written apart from it. Here the fastest method is also the most accurate.</source>
        <translation>แต่ละวิธีคือจุดหนึ่งจุด แสดงเวลามัธยฐานและความผิดพลาดเมื่อเทียบกับคำตอบที่แท้จริงซึ่งคำนวณแยกต่างหาก ในกรณีนี้วิธีที่เร็วที่สุดก็แม่นยำที่สุดด้วย</translation>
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
    <message>
        <source>&amp;Lab: speed against accuracy…</source>
        <translation>ห้องทดลอง: ความเร็วเทียบกับความแม่นยำ… (&amp;L)</translation>
    </message>
    <message>
        <source>Export &amp;handout (PDF)…</source>
        <extracomment>File menu: the lesson as a PDF to print, a page per step.</extracomment>
        <translation>ส่งออกเอกสารประกอบการเรียน (PDF)… (&amp;H)</translation>
    </message>
    <message>
        <source>&amp;Practice: predict, then reveal</source>
        <extracomment>Step menu: exercises on (each exercise step asks for its result before it shows it).</extracomment>
        <translation>ฝึกทำ: คาดคำตอบก่อนดูเฉลย (&amp;P)</translation>
    </message>
    <message>
        <source>&amp;Another one</source>
        <extracomment>Step menu: fresh numbers for the exercises, from the practice set.</extracomment>
        <translation>ข้อใหม่ (&amp;A)</translation>
    </message>
    <message>
        <source>Export the handout of %1</source>
        <translation>ส่งออกเอกสารประกอบการเรียนของ %1</translation>
    </message>
    <message>
        <source>PDF files (*.pdf)</source>
        <translation>ไฟล์ PDF (*.pdf)</translation>
    </message>
    <message>
        <source>Handout written: %1 pages, in %2.</source>
        <translation>บันทึกเอกสารประกอบการเรียน %1 หน้าไว้ที่ %2 แล้ว</translation>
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
    <message>
        <source>Play: sweep this value (a click or a key stops it)</source>
        <extracomment>The play button beside a parameter&apos;s slider.</extracomment>
        <translation>เล่น: เปลี่ยนค่านี้ไปเรื่อย ๆ ให้เห็นภาพเคลื่อนไหว (คลิกหรือกดแป้นใดก็ได้เพื่อหยุด)</translation>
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
    <name>cgstep::Practice</name>
    <message>
        <source>Hint:</source>
        <extracomment>Practice: shown under the question after a wrong first answer.</extracomment>
        <translation>คำใบ้:</translation>
    </message>
</context>
<context>
    <name>cgstep::SpaceView</name>
    <message>
        <source>view turned %1°, tilted %2°</source>
        <extracomment>The world view&apos;s own camera, which the user orbits with the mouse: turned about the vertical, tilted from straight down. Not the lesson&apos;s eye; no θ or φ here.</extracomment>
        <translation>มุมมองของภาพสามมิติ หมุน %1° เอียง %2°</translation>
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
